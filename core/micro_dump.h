#pragma once
// The per-step dumps from which fdem_reduce recomputes the micromechanics offline
// (docs/formats.md, "Micromechanics dumps"). fix fdem/dump writes them with
// write_*_dump and the reducer reads them with read_*_dump, so the format exists once.
// Numbers are written with 17 significant digits: a dump round-trips doubles exactly, so
// the reducer reproduces the in-run values bit for bit.
//
//   contacts.<step>.csv   # fdem contacts step=S lx=LX ly=LY thickness=T
//                         body_p,body_q,sphere_p,sphere_q,nx,ny,fx,fy,branch_x,branch_y,
//                         cpoint_x,cpoint_y               (one row per contact)
//   grains.<step>.csv     # fdem grains step=S lx=LX ly=LY thickness=T
//                         id,x,y,angle,rotation            (one row per body)
#include "core/contact.h"

#include <cstdint>
#include <string>
#include <vector>

namespace fdem {

struct CellHeader {
  std::int64_t step = 0;
  double lx = 0.0, ly = 0.0, thickness = 0.0;
};

struct GrainRecord {
  std::int64_t id = -1;
  double x = 0.0, y = 0.0;
  double angle = 0.0;     // orientation about z, (−π, π]
  double rotation = 0.0;  // accumulated unwrapped rotation since the start of shear
};

struct ContactDump {
  CellHeader cell;
  ContactList contacts;
};
struct GrainDump {
  CellHeader cell;
  std::vector<GrainRecord> grains;
};

std::string contact_dump_name(std::int64_t step);  // "contacts.<step>.csv"
std::string grain_dump_name(std::int64_t step);    // "grains.<step>.csv"

// Written atomically (core/atomic_file.h). Throw std::runtime_error naming the path.
void write_contact_dump(const std::string& path, const ContactDump& dump);
void write_grain_dump(const std::string& path, const GrainDump& dump);

// Throw std::runtime_error "path:line: problem" naming the offending text: a malformed
// header (lx, ly, thickness must be finite and > 0), wrong columns, a row with the wrong
// number of fields, an id that is not an integer, a value that is not a finite number
// (NaN and infinities are refused). CRLF line ends are accepted.
// `lines`, if given, receives the file's line number of each record (for messages).
ContactDump read_contact_dump(const std::string& path, std::vector<std::size_t>* lines = nullptr);
GrainDump read_grain_dump(const std::string& path, std::vector<std::size_t>* lines = nullptr);

}  // namespace fdem
