#include "neighbor/cell_grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace clod {

void CellGrid::build(std::span<const Vec3> positions, const Domain& domain, double min_cell_size,
                     Order order) {
  const std::size_t n = positions.size();
  Vec3 lo, hi;
  for (int a = 0; a < 3; ++a) {
    lo[a] = domain.periodic[a] ? domain.min[a] : 0.0;
    hi[a] = domain.periodic[a] ? domain.max[a] : 0.0;
  }
  bool first = true;
  for (const Vec3& x : positions) {
    for (int a = 0; a < 3; ++a) {
      if (domain.periodic[a]) continue;
      lo[a] = first ? x[a] : std::min(lo[a], x[a]);
      hi[a] = first ? x[a] : std::max(hi[a], x[a]);
    }
    first = false;
  }
  trim_far_tails(positions, domain, min_cell_size, lo, hi);
  // Keep the cell count bounded even when many particles spread far. The bound must not bite in
  // ordinary scenes: a funnel's particles span a tall, mostly empty box (300,000 cells of the
  // contact range for 5,000 particles), and cells grown to fit 8 per particle held ~90 particles
  // each in the pile below, so the search tested ~2,500 candidates per particle. Up to 2^21
  // cells (8 MiB) are always allowed.
  double size = min_cell_size;
  const double max_cells = std::max(8.0 * static_cast<double>(n) + 1000.0, 2097152.0);
  for (;;) {
    // Counted in double: particles far apart (1e20 m) give more cells per axis than an int
    // holds, until the size has grown.
    double total = 1.0;
    std::array<double, 3> dims{};
    for (int a = 0; a < 3; ++a) {
      const double extent = hi[a] - lo[a];
      dims[a] = domain.periodic[a] ? std::max(1.0, std::floor(extent / size))
                                   : std::floor(extent / size) + 1.0;
      total *= dims[a];
    }
    if (total <= max_cells || !std::isfinite(size)) {
      for (int a = 0; a < 3; ++a) dims_[a] = static_cast<int>(std::clamp(dims[a], 1.0, max_cells));
      break;
    }
    size *= std::cbrt(total / max_cells) * 1.01;
  }
  for (int a = 0; a < 3; ++a) {
    periodic_[a] = domain.periodic[a];
    origin_[a] = lo[a];
    // Periodic cells tile the box exactly; open axes use the requested size.
    inv_size_[a] = domain.periodic[a] ? dims_[a] / (hi[a] - lo[a]) : 1.0 / size;
  }

  axes_ = {0, 1, 2};
  if (order == Order::kLongAxisSlowest) {
    int slowest = 2;
    for (int a = 0; a < 2; ++a) {
      if (dims_[a] > 2 * dims_[2] && dims_[a] > dims_[slowest]) slowest = a;
    }
    // The other two keep their order: x before y before z.
    if (slowest == 0) axes_ = {1, 2, 0};
    if (slowest == 1) axes_ = {0, 2, 1};
  }
  const std::size_t cells = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
  cell_of_.resize(n);
  // Counting sort in place, without a second array of cell size (a funnel's grid has ten times
  // more cells than particles, and a fresh array of that size per rebuild cost its page faults
  // and a copy): particles of cell c are counted at c + 2, the prefix sum makes entry c + 1 the
  // start of cell c, and filling advances it to the start of cell c + 1. One entry spare.
  cell_start_.assign(cells + 2, 0);
  const auto [a0, a1, a2] = axes_;
  for (std::size_t i = 0; i < n; ++i) {
    int c[3];
    for (int a = 0; a < 3; ++a) {
      // Clamped before the conversion: a particle beyond a trimmed box (or far beyond it) goes
      // into the border cell on its side. Any two particles closer than a cell then still lie in
      // the same or adjacent cells, which is all the search needs.
      const double u = (positions[i][a] - origin_[a]) * inv_size_[a];
      const double top = dims_[a] - 1;
      c[a] = static_cast<int>(u > 0.0 ? (u < top ? u : top) : 0.0);
    }
    const auto cell = static_cast<std::uint32_t>((c[a2] * dims_[a1] + c[a1]) * dims_[a0] + c[a0]);
    cell_of_[i] = cell;
    ++cell_start_[cell + 2];
  }
  for (std::size_t c = 2; c <= cells; ++c) cell_start_[c] += cell_start_[c - 1];
  sorted_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    sorted_[cell_start_[cell_of_[i] + 1]++] = static_cast<std::uint32_t>(i);
  }
  cell_start_.pop_back();  // cells + 1 entries: cell c spans [start[c], start[c + 1])
  in_slot_order_ = true;
  for (std::size_t k = 0; k < n && in_slot_order_; ++k) in_slot_order_ = sorted_[k] == k;
}

void CellGrid::trim_far_tails(std::span<const Vec3> positions, const Domain& domain,
                              double cell_size, Vec3& lo, Vec3& hi) {
  // A few grains far from the rest (one rolled away across a plate, one about to leave the
  // domain) stretch the particles' box: in a funnel a few strays made it 1.3 million cells for
  // 18,000 particles, and clearing and summing that many cells was a sixth of each rebuild.
  // When the box would hold more than 16 cells per particle, each open axis loses the tails
  // that hold at most 1/256 of the particles (64 at most), if that halves the cells at least;
  // the grid spans the rest, and the strays are binned in its border cells (build()). Dense
  // scenes never reach the threshold.
  const std::size_t n = positions.size();
  const std::size_t tail = std::min<std::size_t>(64, n / 256);
  if (tail == 0) return;
  const auto cells_of = [&](const Vec3& a, const Vec3& b) {
    double total = 1.0;
    for (int k = 0; k < 3; ++k) total *= std::floor((b[k] - a[k]) / cell_size) + 1.0;
    return total;
  };
  const double budget = 16.0 * static_cast<double>(n) + 4096.0;
  if (!(cells_of(lo, hi) > budget)) return;
  constexpr std::size_t kBins = 1024;
  std::array<std::size_t, kBins> count{};
  Vec3 trimmed_lo = lo, trimmed_hi = hi;
  for (int a = 0; a < 3; ++a) {
    if (domain.periodic[a] || !(hi[a] > lo[a])) continue;
    count.fill(0);
    const double per_bin = kBins / (hi[a] - lo[a]);
    for (const Vec3& x : positions) {
      const double u = (x[a] - lo[a]) * per_bin;
      ++count[static_cast<std::size_t>(u > 0.0 ? (u < kBins - 1.0 ? u : kBins - 1.0) : 0.0)];
    }
    // The first and last bins after which more than `tail` particles have been passed.
    std::size_t first = 0, passed = count[0];
    while (first + 1 < kBins && passed <= tail) passed += count[++first];
    std::size_t last = kBins - 1;
    passed = count[last];
    while (last > first && passed <= tail) passed += count[--last];
    const double bin = (hi[a] - lo[a]) / kBins;
    trimmed_lo[a] = lo[a] + static_cast<double>(first) * bin;
    trimmed_hi[a] =
        std::max(trimmed_lo[a], std::min(hi[a], lo[a] + static_cast<double>(last + 1) * bin));
  }
  // Only strays are left out: a sparse but even cloud loses a sliver, and keeps its box.
  if (cells_of(trimmed_lo, trimmed_hi) > 0.5 * cells_of(lo, hi)) return;
  lo = trimmed_lo;
  hi = trimmed_hi;
}

void CellGrid::neighbor_cells(std::uint32_t cell, std::vector<std::uint32_t>& out) const {
  out.clear();
  const int cx = static_cast<int>(cell % static_cast<std::uint32_t>(dims_[0]));
  const int cy = static_cast<int>((cell / static_cast<std::uint32_t>(dims_[0])) %
                                  static_cast<std::uint32_t>(dims_[1]));
  const int cz = static_cast<int>(cell / static_cast<std::uint32_t>(dims_[0] * dims_[1]));
  const int centre[3] = {cx, cy, cz};
  int choices[3][3];
  int counts[3];
  for (int a = 0; a < 3; ++a) {
    counts[a] = 0;
    for (int d = -1; d <= 1; ++d) {
      int c = centre[a] + d;
      if (periodic_[a]) {
        c = (c + dims_[a]) % dims_[a];
      } else if (c < 0 || c >= dims_[a]) {
        continue;
      }
      bool seen = false;
      for (int k = 0; k < counts[a]; ++k) seen = seen || choices[a][k] == c;
      if (!seen) choices[a][counts[a]++] = c;
    }
  }
  for (int iz = 0; iz < counts[2]; ++iz)
    for (int iy = 0; iy < counts[1]; ++iy)
      for (int ix = 0; ix < counts[0]; ++ix)
        out.push_back(static_cast<std::uint32_t>(
            (choices[2][iz] * dims_[1] + choices[1][iy]) * dims_[0] + choices[0][ix]));
  std::sort(out.begin(), out.end());
}

}  // namespace clod
