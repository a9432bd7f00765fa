#pragma once
// STL files (ASCII and binary) to and from TriangleMesh.
//
// STL stores each triangle's three corners on their own (a "triangle soup"); reading welds
// coincident corners back into shared vertices so that the topology can be checked
// (check_closed_and_oriented). The facet normals in the file are not used: orientation comes
// from the corner order (counter-clockwise seen from outside), as the format specifies; the
// normals that disagree with it are counted in StlInfo.
//
// Binary: 80-byte header (must not begin with "solid"), uint32 triangle count, then per
// triangle 12 little-endian float32 (normal, 3 corners) and a uint16 attribute: 84 + 50 N bytes.
// A file is read as binary when its size is exactly 84 + 50 N for the N in its header,
// otherwise as ASCII if it begins with "solid". Binary stores float32, so writing rounds
// coordinates to about 7 significant digits; ASCII is written with the shortest decimal that
// reads back to the same double (exact round trip).
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/error.hpp"
#include "geometry/triangle_mesh.hpp"

namespace clod {

/// A file that cannot be read or written; the message names the file, the line (ASCII) or
/// byte offset (binary) and what to do.
/// An InputError (exit 2).
class StlError : public InputError {
 public:
  using InputError::InputError;
};

struct StlReadOptions {
  /// Multiplies every coordinate: 0.001 for a file in millimetres (CAD's usual unit), 1 for
  /// metres. Must be finite and > 0.
  double scale = 1.0;
  /// Corners closer than merge_tolerance × (bounding-box diagonal) become one vertex. 0 merges
  /// only bitwise-equal coordinates, which is what CAD exporters write for shared corners; a
  /// value like 1e-6 repairs files whose shared corners differ by rounding.
  double merge_tolerance = 0.0;
};

/// What reading found besides the mesh.
struct StlInfo {
  bool binary = false;
  std::string solid_name;             ///< ASCII "solid NAME" (of the first solid); binary: empty
  std::size_t facets = 0;             ///< triangles in the file
  std::size_t merged_vertices = 0;    ///< 3 × facets − vertices kept
  std::size_t dropped_triangles = 0;  ///< facets that collapsed when their corners merged
  std::size_t flipped_normals = 0;    ///< facet normals opposite to their corner order
};

/// Reads an ASCII or binary STL file; coordinates × options.scale. Throws StlError.
TriangleMesh read_stl(const std::string& path, const StlReadOptions& options = {},
                      StlInfo* info = nullptr);

/// The same from bytes in memory; `source` names them in error messages.
TriangleMesh parse_stl(std::string_view bytes, const std::string& source,
                       const StlReadOptions& options = {}, StlInfo* info = nullptr);

enum class StlFormat { binary, ascii };

struct StlWriteOptions {
  StlFormat format = StlFormat::binary;
  double scale = 1.0;               ///< coordinates × scale in the file (1000 writes millimetres)
  std::string solid_name = "clod";  ///< ASCII "solid NAME"; binary header text
};

/// The file's bytes.
std::string format_stl(const TriangleMesh& mesh, const StlWriteOptions& options = {});

/// Writes the file whole or not at all (temporary file in the same folder, then rename).
/// Throws StlError.
void write_stl(const TriangleMesh& mesh, const std::string& path,
               const StlWriteOptions& options = {});

}  // namespace clod
