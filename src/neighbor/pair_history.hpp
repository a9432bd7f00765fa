#pragma once
// The contact history of a neighbour list's pairs, stored by the fields each step needs.
//
// A ContactHistory is 64 B: the tangential spring, the JKR root, the flag and the EPSD rolling
// spring. The pair loop reads the first two of every pair in reach and writes them back, so they
// sit together, 32 B an entry, two to a cache line. The flag is a byte of its own: the pair loop
// reads it for every pair out of range, to learn whether there is a history and a share to clear.
// The rolling spring, which only the EPSD rolling model fills, has storage only once some entry
// needs it (Simulation asks for it when a material pair uses that model). Half the memory of whole
// entries, and half the bytes the pair loop and the rebuild move; every field reads back exactly as
// it was set, except the flag, which is stored as 0 or 1 (the law writes only those).
#include <cstdint>
#include <span>
#include <vector>

#include "contact/contact_history.hpp"
#include "math/vec3.hpp"

namespace clod {

class PairHistory {
 public:
  /// The fields the pair loop reads at every pair in reach.
  struct alignas(32) Spring {
    Vec3 tangential;
    double jkr_root = 0.0;
  };

  std::size_t size() const { return spring_.size(); }
  /// Makes room for `n` entries whose contents are about to be overwritten (set or clear each):
  /// when it grows, the old storage is released first and a quarter more is reserved.
  void resize_for_overwrite(std::size_t n);
  /// Keeps rolling springs from now on (storage for every entry, all empty where new).
  void keep_rolling_springs();
  bool keeps_rolling_springs() const { return keep_rolling_; }

  ContactHistory get(std::size_t k) const {
    return {spring_[k].tangential, keep_rolling_ ? rolling_[k] : Vec3{},
            bonded_[k] != 0 ? 1.0 : 0.0, spring_[k].jkr_root};
  }
  /// Stores h at k. A rolling spring switches on their storage if it was off: that allocates,
  /// so the simulation switches it on before any parallel loop can store one.
  void set(std::size_t k, const ContactHistory& h) {
    spring_[k] = {h.tangential, h.jkr_root};
    bonded_[k] = h.bonded != 0.0 ? 1 : 0;
    if (!keep_rolling_ && !is_zero(h.rolling)) keep_rolling_springs();
    if (keep_rolling_) rolling_[k] = h.rolling;
  }
  /// A contact that acts, with a law that leaves the rolling spring empty.
  void set_acting(std::size_t k, const Vec3& tangential, double jkr_root) {
    spring_[k] = {tangential, jkr_root};
    bonded_[k] = 1;
  }
  void clear(std::size_t k) {
    spring_[k] = Spring{};
    bonded_[k] = 0;
    if (keep_rolling_) rolling_[k] = Vec3{};
  }
  bool bonded(std::size_t k) const { return bonded_[k] != 0; }
  /// As is_empty(get(k)).
  bool empty_at(std::size_t k) const {
    return bonded_[k] == 0 && is_zero(spring_[k].tangential) && spring_[k].jkr_root == 0.0 &&
           (!keep_rolling_ || is_zero(rolling_[k]));
  }
  const Spring* springs() const { return spring_.data(); }

  /// Every entry whole, in order (a checkpoint's form).
  std::vector<ContactHistory> unpacked() const;
  /// Entries [first, first + out.size()) whole.
  void unpack(std::size_t first, std::span<ContactHistory> out) const;
  /// Replaces the contents with `entries` (switching rolling springs on if one has one).
  void assign(std::span<const ContactHistory> entries);

 private:
  static bool is_zero(const Vec3& v) { return v.x == 0.0 && v.y == 0.0 && v.z == 0.0; }
  std::vector<Spring> spring_;
  std::vector<std::uint8_t> bonded_;
  std::vector<Vec3> rolling_;  // size() entries once keep_rolling_, else none
  bool keep_rolling_ = false;
};

}  // namespace clod
