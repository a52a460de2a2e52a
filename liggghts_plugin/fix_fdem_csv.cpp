#include "liggghts_plugin/fix_fdem_csv.h"
#include "liggghts_plugin/style_timer.h"
#include "liggghts_plugin/fix_fdem_biaxial.h"

#include "comm.h"
#include "compute.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "modify.h"
#include "update.h"
#include "variable.h"

#include <fmt/format.h>

#include <cstdio>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr const char* kStyle = "fix fdem/csv";
}

// fix ID group fdem/csv N FILE NAME VALUE [NAME VALUE ...]
//   VALUE = step | time | v_NAME | c_ID | c_ID[i] | f_ID | f_ID[i]
// Rows go to FILE.part, which becomes FILE when the fix is deleted (unfix or end of
// input), so FILE is never half-written.
FixFdemCsv::FixFdemCsv(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  if (narg < 7 || (narg - 5) % 2 != 0)
    error->all(FLERR, fmt::format("Illegal {} command: expected 'N FILE NAME VALUE "
                                  "[NAME VALUE ...]'", kStyle).c_str());
  nevery = force->inumeric(FLERR, arg[3]);
  if (nevery < 1) error->all(FLERR, fmt::format("Illegal {} command: N < 1", kStyle).c_str());
  path_ = arg[4];
  for (int i = 5; i < narg; i += 2) {
    Column c;
    c.name = arg[i];
    c.text = arg[i + 1];
    const std::string v = c.text;
    if (v == "step") {
      c.source = Source::STEP;
    } else if (v == "time") {
      c.source = Source::TIME;
    } else if (v.size() > 2 && v[1] == '_' && (v[0] == 'v' || v[0] == 'c' || v[0] == 'f')) {
      c.source = v[0] == 'v' ? Source::VARIABLE : v[0] == 'c' ? Source::COMPUTE : Source::FIX;
      std::string id = v.substr(2);
      const auto open = id.find('[');
      if (open != std::string::npos) {
        if (id.back() != ']' || c.source == Source::VARIABLE)
          error->all(FLERR, fmt::format("Illegal {} command: bad value '{}' for column '{}'",
                                        kStyle, v, c.name).c_str());
        c.index = std::atoi(id.substr(open + 1, id.size() - open - 2).c_str());
        if (c.index < 1)
          error->all(FLERR, fmt::format("Illegal {} command: index in '{}' must be >= 1",
                                        kStyle, v).c_str());
        id = id.substr(0, open);
      }
      c.id = id;
    } else {
      error->all(FLERR, fmt::format("Illegal {} command: column '{}' value '{}' is not step, "
                                    "time, v_, c_ or f_", kStyle, c.name, v).c_str());
    }
    columns_.push_back(c);
  }
  if (comm->me == 0) {
    fp_ = std::fopen((path_ + ".part").c_str(), "w");
    if (!fp_)
      error->one(FLERR, fmt::format("{}: cannot open '{}.part' for writing", kStyle,
                                    path_).c_str());
    // A run resumed with settings other than those its restart file records
    // (allow_changed_settings 1 of fix fdem/biaxial) says so above the header, in comment
    // lines that CSV readers skip.
    for (int i = 0; i < modify->nfix; ++i)
      if (auto* box = dynamic_cast<FixFdemBiaxial*>(modify->fix[i])) {
        const std::string& note = box->changed_settings_note();
        for (std::size_t at = 0; at < note.size();) {
          const std::size_t end = note.find('\n', at);
          std::fprintf(fp_, "# %s\n", note.substr(at, end - at).c_str());
          at = end == std::string::npos ? note.size() : end + 1;
        }
      }
    for (std::size_t k = 0; k < columns_.size(); ++k)
      std::fprintf(fp_, "%s%s", k ? "," : "", columns_[k].name.c_str());
    std::fprintf(fp_, "\n");
    std::fflush(fp_);
  }
}

FixFdemCsv::~FixFdemCsv() {
  if (fp_) {
    std::fclose(fp_);
    std::rename((path_ + ".part").c_str(), path_.c_str());
  }
}

int FixFdemCsv::setmask() { return END_OF_STEP; }

void FixFdemCsv::init() {
  for (Column& c : columns_) {
    if (c.source == Source::VARIABLE) {
      c.slot = input->variable->find(const_cast<char*>(c.id.c_str()));
      if (c.slot < 0 || !input->variable->equalstyle(c.slot))
        error->all(FLERR, fmt::format("{}: column '{}': '{}' is not an equal-style variable",
                                      kStyle, c.name, c.id).c_str());
    } else if (c.source == Source::COMPUTE) {
      c.slot = modify->find_compute(c.id.c_str());
      if (c.slot < 0)
        error->all(FLERR, fmt::format("{}: column '{}': no compute '{}'", kStyle, c.name,
                                      c.id).c_str());
      Compute* cp = modify->compute[c.slot];
      if ((c.index == 0 && !cp->scalar_flag) ||
          (c.index > 0 && (!cp->vector_flag || c.index > cp->size_vector)))
        error->all(FLERR, fmt::format("{}: column '{}': compute '{}' has no {}", kStyle,
                                      c.name, c.id, c.text).c_str());
    } else if (c.source == Source::FIX) {
      c.slot = modify->find_fix(c.id.c_str());
      if (c.slot < 0)
        error->all(FLERR, fmt::format("{}: column '{}': no fix '{}'", kStyle, c.name,
                                      c.id).c_str());
      Fix* f = modify->fix[c.slot];
      if ((c.index == 0 && !f->scalar_flag) ||
          (c.index > 0 && (!f->vector_flag || c.index > f->size_vector)))
        error->all(FLERR, fmt::format("{}: column '{}': fix '{}' has no {}", kStyle, c.name,
                                      c.id, c.text).c_str());
    }
  }
}

// The state a run starts from is a row too (e.g. ε_a = 0 at the start of shear), once.
void FixFdemCsv::setup(int) {
  if (update->ntimestep % nevery == 0) write_row();
}

void FixFdemCsv::end_of_step() {
  const fdem::ScopedStyleTime timer(kStyle);
  write_row();
}

// The state a run ends in is a row too (e.g. the final strain of a shear whose length is
// not a multiple of N).
void FixFdemCsv::post_run() { write_row(); }

double FixFdemCsv::value(Column& c) {
  switch (c.source) {
    case Source::STEP: return static_cast<double>(update->ntimestep);
    case Source::TIME: return update->get_cur_time();
    case Source::VARIABLE: return input->variable->compute_equal(c.slot);
    case Source::COMPUTE: {
      Compute* cp = modify->compute[c.slot];
      if (c.index == 0) {
        if (cp->invoked_scalar != update->ntimestep) cp->compute_scalar();
        return cp->scalar;
      }
      if (cp->invoked_vector != update->ntimestep) cp->compute_vector();
      return cp->vector[c.index - 1];
    }
    case Source::FIX: {
      Fix* f = modify->fix[c.slot];
      return c.index == 0 ? f->compute_scalar() : f->compute_vector(c.index - 1);
    }
  }
  return 0.0;
}

void FixFdemCsv::write_row() {
  if (last_written_ == update->ntimestep) return;
  last_written_ = update->ntimestep;
  modify->clearstep_compute();
  std::string row;
  // Every rank evaluates (computes and variables are collective); rank 0 writes.
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    const double v = value(columns_[k]);
    if (k) row += ',';
    if (columns_[k].source == Source::STEP) row += fmt::format("{}", update->ntimestep);
    else row += fmt::format("{:.10g}", v);
  }
  modify->addstep_compute(update->ntimestep + nevery);
  if (fp_) {
    std::fprintf(fp_, "%s\n", row.c_str());
    std::fflush(fp_);
  }
}
