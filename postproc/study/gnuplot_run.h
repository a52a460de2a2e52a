#pragma once
// Running one gnuplot script: started without a shell (argv only), drawing into a
// temporary PNG next to the target that is renamed into place, so a failed plot leaves
// no half-drawn figure.
#include <string>

namespace fdem::study {

// gnuplot -e "<expression>; out='<tmp png>'" <script>. Throws std::runtime_error with the
// script, the exit status and the target if gnuplot is missing, fails or writes nothing.
void run_gnuplot(const std::string& script, const std::string& expression,
                 const std::string& png);

}  // namespace fdem::study
