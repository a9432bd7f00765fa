# Geometry: triangle meshes, STL files, generated shapes, closest point on a triangle.
# Plain math on plain data; knows nothing about particles.
add_library(clod_geometry STATIC
  triangle_mesh.cpp
  stl.cpp
  shapes.cpp
  immersion.cpp
  punch_spec.cpp
  plane_cut.cpp
  mesh_split.cpp
  mass_properties.cpp
)
target_include_directories(clod_geometry PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_features(clod_geometry PUBLIC cxx_std_20)
