# tipover_loader: a URDF (urdfdom) and its robot profile (JSON) become a Model and a RobotDescription;
# meshes are read through assimp (a private detail), for base plates and for drawing.
find_package(urdfdom REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(assimp REQUIRED)
# TinyXML is urdfdom's own XML parser; the loader uses it for line numbers and document order.
find_path(TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)
find_library(TINYXML_LIBRARY tinyxml REQUIRED)

add_library(tipover_loader STATIC
  src/base_plate.cpp
  src/mesh.cpp
  src/builtin_models.cpp
  src/mesh_paths.cpp
  src/profile.cpp
  src/robot_builder.cpp
  src/contacts.cpp
  src/drive.cpp
  src/ground_points.cpp
  src/assembly.cpp
  src/urdf_checks.cpp
  src/urdf_reader.cpp
)
target_include_directories(tipover_loader
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(tipover_loader SYSTEM PRIVATE ${TINYXML_INCLUDE_DIR})
target_link_libraries(tipover_loader
  PUBLIC tipover_core
  PRIVATE urdfdom::urdfdom_model nlohmann_json::nlohmann_json assimp::assimp ${TINYXML_LIBRARY})
target_compile_definitions(tipover_loader PRIVATE
  TIXML_USE_STL
  TIPOVER_MODELS_SOURCE_DIR="${TIPOVER_MODELS_SOURCE_DIR}"
  TIPOVER_MODELS_INSTALL_DIR="${TIPOVER_MODELS_INSTALL_DIR}")
target_link_libraries(tipover_loader PRIVATE tipover_warnings)
