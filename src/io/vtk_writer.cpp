#include "io/vtk_writer.hpp"

#include <cstdint>
#include <cstring>
#include <sstream>

namespace clod {

namespace {

/// Collects appended-data blocks (UInt64 byte count + raw little-endian payload).
class AppendedData {
 public:
  template <class T>
  std::uint64_t add(const T* data, std::size_t count) {
    const std::uint64_t offset = bytes_.size();
    const std::uint64_t size = count * sizeof(T);
    append(&size, sizeof size);
    append(data, static_cast<std::size_t>(size));
    return offset;
  }
  const std::string& bytes() const { return bytes_; }

 private:
  void append(const void* data, std::size_t size) {
    bytes_.append(static_cast<const char*>(data), size);
  }
  std::string bytes_;
};

}  // namespace

std::string particles_vtu(const Particles& p) {
  const std::size_t n = p.size();
  AppendedData data;
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\""
      << n << "\" NumberOfCells=\"" << n
      << "\">\n<PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  auto array = [&](const char* type, const char* name, int components, std::uint64_t offset) {
    xml << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\""
        << components << "\" format=\"appended\" offset=\"" << offset << "\"/>\n";
  };
  array("Int64", "id", 1, data.add(p.id.data(), n));
  array("Float64", "radius", 1, data.add(p.radius.data(), n));
  array("Int32", "material", 1, data.add(p.material.data(), n));
  array("Int32", "tag", 1, data.add(p.tag.data(), n));
  static_assert(sizeof(Vec3) == 3 * sizeof(double));
  array("Float64", "velocity", 3,
        data.add(reinterpret_cast<const double*>(p.velocity.data()), 3 * n));
  array("Float64", "angular_velocity", 3,
        data.add(reinterpret_cast<const double*>(p.angular_velocity.data()), 3 * n));
  array("Float64", "force", 3, data.add(reinterpret_cast<const double*>(p.force.data()), 3 * n));
  xml << "</PointData>\n<Points>\n";
  array("Float64", "position", 3,
        data.add(reinterpret_cast<const double*>(p.position.data()), 3 * n));
  xml << "</Points>\n<Cells>\n";
  std::vector<std::int64_t> connectivity(n), offsets(n);
  for (std::size_t i = 0; i < n; ++i) {
    connectivity[i] = static_cast<std::int64_t>(i);
    offsets[i] = static_cast<std::int64_t>(i + 1);
  }
  const std::vector<std::uint8_t> types(n, 1);  // VTK_VERTEX
  array("Int64", "connectivity", 1, data.add(connectivity.data(), n));
  array("Int64", "offsets", 1, data.add(offsets.data(), n));
  array("UInt8", "types", 1, data.add(types.data(), n));
  xml << "</Cells>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
  std::string out = xml.str();
  out += data.bytes();
  out += "\n</AppendedData>\n</VTKFile>\n";
  return out;
}

std::string meshes_vtp(const std::vector<MeshBody>& meshes) {
  std::vector<double> points;
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<std::int32_t> mesh_index;
  std::int64_t base = 0;
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    if (!meshes[m].write_vtk) continue;
    for (const Vec3& v : meshes[m].world) points.insert(points.end(), {v.x, v.y, v.z});
    for (const TriangleIndices& t : meshes[m].local.triangles) {
      for (std::uint32_t c : t) connectivity.push_back(base + c);
      offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
      mesh_index.push_back(static_cast<std::int32_t>(m));
    }
    base += static_cast<std::int64_t>(meshes[m].world.size());
  }
  AppendedData data;
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" "
         "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<PolyData>\n<Piece NumberOfPoints=\""
      << points.size() / 3 << "\" NumberOfPolys=\"" << offsets.size() << "\">\n";
  auto array = [&](const char* type, const char* name, int components, std::uint64_t offset) {
    xml << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\""
        << components << "\" format=\"appended\" offset=\"" << offset << "\"/>\n";
  };
  xml << "<CellData Scalars=\"mesh\">\n";
  array("Int32", "mesh", 1, data.add(mesh_index.data(), mesh_index.size()));
  xml << "</CellData>\n<Points>\n";
  array("Float64", "position", 3, data.add(points.data(), points.size()));
  xml << "</Points>\n<Polys>\n";
  array("Int64", "connectivity", 1, data.add(connectivity.data(), connectivity.size()));
  array("Int64", "offsets", 1, data.add(offsets.data(), offsets.size()));
  xml << "</Polys>\n</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_";
  std::string out = xml.str();
  out += data.bytes();
  out += "\n</AppendedData>\n</VTKFile>\n";
  return out;
}

std::string pvd_collection(const std::vector<PvdEntry>& entries) {
  std::ostringstream xml;
  xml.precision(17);
  xml << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const PvdEntry& e : entries) {
    xml << "<DataSet timestep=\"" << e.time << "\" part=\"" << e.part << "\" file=\"" << e.file
        << "\"/>\n";
  }
  xml << "</Collection>\n</VTKFile>\n";
  return xml.str();
}

}  // namespace clod
