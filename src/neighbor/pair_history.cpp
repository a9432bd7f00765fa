#include "neighbor/pair_history.hpp"

#include "neighbor/regrow.hpp"

namespace clod {

void PairHistory::resize_for_overwrite(std::size_t n) {
  regrow(spring_, n);
  regrow(bonded_, n);
  if (keep_rolling_) regrow(rolling_, n);
}

void PairHistory::keep_rolling_springs() {
  if (keep_rolling_) return;
  keep_rolling_ = true;
  rolling_.reserve(spring_.capacity());
  rolling_.assign(spring_.size(), Vec3{});
}

void PairHistory::unpack(std::size_t first, std::span<ContactHistory> out) const {
  for (std::size_t q = 0; q < out.size(); ++q) out[q] = get(first + q);
}

std::vector<ContactHistory> PairHistory::unpacked() const {
  std::vector<ContactHistory> all(size());
  unpack(0, all);
  return all;
}

void PairHistory::assign(std::span<const ContactHistory> entries) {
  resize_for_overwrite(entries.size());
  for (std::size_t k = 0; k < entries.size(); ++k) set(k, entries[k]);
}

}  // namespace clod
