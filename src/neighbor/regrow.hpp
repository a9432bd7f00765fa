#pragma once
#include <cstddef>
#include <vector>

namespace clod {

/// Resizes a buffer whose contents are about to be overwritten. When it must grow, the old
/// storage is released before the new is touched (a plain resize copies the old into the new,
/// and holds both: the peak memory of a long run), and it grows by a quarter more than asked,
/// so that a slowly densifying bed does not reallocate at every build.
template <class T>
void regrow(std::vector<T>& v, std::size_t size) {
  if (size > v.capacity()) {
    v.clear();
    v.reserve(size + size / 4);
  }
  v.resize(size);
}

}  // namespace clod
