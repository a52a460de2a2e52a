#pragma once
// Dense 0..N-1 indices for the body ids of a sample. Contacts carry body ids as dumped
// (0-based or LIGGGHTS body ids); per-body sums need array slots, and a sorted id list
// makes the slot order — hence every per-body output — independent of MPI ranks.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fdem {

class BodyIndex {
 public:
  // Ids need not be sorted; duplicates are an error (std::invalid_argument naming the id).
  explicit BodyIndex(std::vector<std::int64_t> ids);

  std::size_t size() const { return ids_.size(); }
  // Throws std::out_of_range naming the id if it is not a body of the sample.
  std::size_t index_of(std::int64_t id) const;
  std::int64_t id_at(std::size_t index) const { return ids_[index]; }
  const std::vector<std::int64_t>& ids() const { return ids_; }

 private:
  std::vector<std::int64_t> ids_;  // sorted ascending
};

}  // namespace fdem
