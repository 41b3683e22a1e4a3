# Install rules (`cmake --install build --prefix P`):
#   P/bin/dem2d, dem3d                       the programs
#   P/lib/libbase_roughness_dem.so            the library: one shared object
#                                             made of the layers' libraries (DEM_LAYERS)
#   P/include/base_roughness_dem/core/...     its headers, included as in the
#                                             source tree ("core/roughness/roughness.hpp")
#   P/share/base_roughness_dem/               slip_thresholds.json, presets/, protocols/, examples/
#                                             (the example bases, and cpp/: the C++ example)
#   P/lib/cmake/base_roughness_dem/           find_package(base_roughness_dem CONFIG):
#                                             target base_roughness_dem::dem
#   P/lib/pkgconfig/base_roughness_dem.pc     pkg-config --cflags --libs base_roughness_dem
#   P/<DEM_PYTHON_INSTALL_DIR>/base_roughness the Python module (python/CMakeLists.txt)
include(CMakePackageConfigHelpers)

set(DEM_LAYER_OBJECTS)
foreach(t ${DEM_LAYERS})
  list(APPEND DEM_LAYER_OBJECTS $<TARGET_OBJECTS:${t}>)
endforeach()
add_library(base_roughness_dem SHARED ${DEM_LAYER_OBJECTS})
set_target_properties(base_roughness_dem PROPERTIES
  EXPORT_NAME dem VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(base_roughness_dem INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/${PROJECT_NAME}>)
target_compile_features(base_roughness_dem INTERFACE cxx_std_20)
target_link_libraries(base_roughness_dem
  PUBLIC Eigen3::Eigen
  PRIVATE CGAL::CGAL OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json ${VTK_LIBRARIES} ZLIB::ZLIB)

install(TARGETS dem2d dem3d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS base_roughness_dem EXPORT base_roughness_dem_targets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The headers of the library's interface; the implementation headers of the
# vector law pass (xsimd) and of the VTK error capture stay private.
install(DIRECTORY core dim2 dim3 DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${PROJECT_NAME}
        FILES_MATCHING PATTERN "*.hpp" PATTERN "law_pass_impl.hpp" EXCLUDE PATTERN "vtk_errors.hpp" EXCLUDE)
install(FILES data/slip_thresholds.json DESTINATION ${DEM_INSTALL_DATADIR})
install(DIRECTORY data/presets data/protocols data/examples DESTINATION ${DEM_INSTALL_DATADIR})
# The C++ example a consumer builds against the installed package (docs/api.md).
install(FILES examples/cpp/base_roughness_example.cpp examples/cpp/CMakeLists.txt
        DESTINATION ${DEM_INSTALL_DATADIR}/examples/cpp)

set(DEM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/${PROJECT_NAME})
install(EXPORT base_roughness_dem_targets NAMESPACE ${PROJECT_NAME}::
        FILE ${PROJECT_NAME}-targets.cmake DESTINATION ${DEM_CMAKE_DIR})
configure_package_config_file(cmake/config.cmake.in
  ${PROJECT_BINARY_DIR}/${PROJECT_NAME}-config.cmake INSTALL_DESTINATION ${DEM_CMAKE_DIR}
  PATH_VARS DEM_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/${PROJECT_NAME}-config-version.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/${PROJECT_NAME}-config.cmake
              ${PROJECT_BINARY_DIR}/${PROJECT_NAME}-config-version.cmake
        DESTINATION ${DEM_CMAKE_DIR})

configure_file(cmake/pkg-config.pc.in ${PROJECT_BINARY_DIR}/${PROJECT_NAME}.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/${PROJECT_NAME}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
