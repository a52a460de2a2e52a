#include "liggghts_plugin/driver_options.h"

#include "fdem_version.h"

#include <filesystem>
#include <map>
#include <system_error>

namespace fdem::driver {

namespace fs = std::filesystem;

namespace {

bool is(const std::string& a, const char* long_name, const char* short_name) {
  return a == long_name || a == short_name;
}

}  // namespace

CommandLine scan(int argc, char** argv) {
  CommandLine cl;
  for (int i = 0; i < argc; ++i) cl.args.emplace_back(argv[i]);
  const int n = static_cast<int>(cl.args.size());
  for (int i = 1; i < n; ++i) {
    const std::string& a = cl.args[i];
    if (is(a, "-help", "-h")) {
      cl.help = true;
    } else if (a == "--version" || a == "-version") {
      cl.version = true;
    } else if (is(a, "-in", "-i")) {
      if (i + 1 < n) cl.in_value = ++i;
    } else if (is(a, "-var", "-v")) {
      // -var NAME VALUE ...: the values run to the next argument starting with '-'.
      if (i + 1 >= n) break;
      const std::string name = cl.args[++i];
      const int first = i + 1;
      while (i + 1 < n && cl.args[i + 1][0] != '-') ++i;
      if (name == "scripts") cl.scripts_given = true;
      if (name == "out" && first <= i) cl.out_value = first;
    }
  }
  return cl;
}

std::string installed_scripts_dir(const std::string& exe_path) {
  std::error_code ec;
  const fs::path exe = fs::canonical(exe_path, ec);
  if (ec) return "";
  const fs::path dir = (exe.parent_path() / FDEM_SCRIPTS_FROM_BIN).lexically_normal();
  if (!fs::is_regular_file(dir / "in.fdem_defaults", ec)) return "";
  return dir.string();
}

std::string add_script_defaults(CommandLine& cl, const std::string& installed) {
  if (cl.in_value < 0) return "";
  std::string& in = cl.args[cl.in_value];
  std::error_code ec;
  if (!fs::exists(in, ec) && !installed.empty() && fs::path(in).filename() == fs::path(in) &&
      fs::is_regular_file(fs::path(installed) / in, ec))
    in = (fs::path(installed) / in).string();
  if (cl.scripts_given) return "";
  const fs::path folder = fs::absolute(fs::path(in), ec).parent_path();
  if (ec || !fs::is_regular_file(folder / "in.fdem_defaults", ec)) return "";
  const std::string dir = folder.lexically_normal().string();
  cl.args.insert(cl.args.end(), {"-var", "scripts", dir});
  cl.scripts_given = true;
  return dir;
}

std::string make_directories(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return ec.message();
  if (!fs::is_directory(dir, ec)) return "it exists and is not a folder";
  return "";
}

std::string styles_help(const std::vector<std::pair<std::string, std::string>>& styles) {
  // LAMMPS's help layout: "* Fix styles" and the names in columns of 32 characters.
  std::map<std::string, std::vector<std::string>> by_kind;
  for (const auto& [kind, name] : styles) by_kind[kind].push_back(name);
  std::string text =
      "\nFourierDEM styles of this executable (registered by liggghts_fdem; "
      "docs/liggghts_fdem.md lists their pages)\n";
  const std::pair<const char*, const char*> order[] = {
      {"fix", "Fix styles"}, {"compute", "Compute styles"}, {"pair", "Pair styles"},
      {"command", "Command styles"}};
  for (const auto& [kind, title] : order) {
    auto it = by_kind.find(kind);
    if (it == by_kind.end()) continue;
    text += std::string("\n* ") + title + " (FourierDEM):\n\n";
    int column = 0;
    for (const std::string& name : it->second) {
      std::string cell = name;
      if (cell.size() < 32) cell.resize(32, ' ');
      else cell += ' ';
      text += cell;
      if (++column == 5) {
        text += '\n';
        column = 0;
      }
    }
    if (column) text += '\n';
    if (kind == "pair")
      text += "  (gran: LIGGGHTS's pair style with the project's force loop for model "
              "hooke/stiffness tangential history; docs/pair_gran_fdem.md)\n";
  }
  return text;
}

}  // namespace fdem::driver
