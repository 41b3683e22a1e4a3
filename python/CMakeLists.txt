# The Python package base_roughness: base_roughness/__init__.py (the typed,
# documented functions) over the compiled base_roughness._core (bindings.cpp,
# pybind11 from Debian). The build tree holds an importable package in
# ${CMAKE_BINARY_DIR}/python (PYTHONPATH=build/python); `cmake --install`
# puts it under <prefix>/${DEM_PYTHON_INSTALL_DIR}.
pybind11_add_module(_core MODULE NO_EXTRAS bindings.cpp)
target_link_libraries(_core PRIVATE dem_options dem_core Boost::program_options)
target_compile_definitions(_core PRIVATE DEM_VERSION="${PROJECT_VERSION}")
target_compile_options(_core PRIVATE ${DEM_WARNINGS})
set(DEM_PYTHON_BUILD_DIR ${CMAKE_BINARY_DIR}/python)
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${DEM_PYTHON_BUILD_DIR}/base_roughness)

# Where the package is installed, relative to the prefix: Debian's python3
# reads <prefix>/lib/python3.X/dist-packages for /usr/local; elsewhere
# site-packages.
execute_process(COMMAND ${Python3_EXECUTABLE} -c
                  "import sys; print('dist-packages' if any(p.endswith('dist-packages') for p in sys.path) else 'site-packages')"
                OUTPUT_VARIABLE dem_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(DEM_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${dem_site}"
    CACHE STRING "Install directory of the Python package, relative to the prefix")

# The pure-Python files, copied into the build tree's package.
set(dem_python_files __init__.py chute.py py.typed)
foreach(f ${dem_python_files})
  configure_file(base_roughness/${f} ${DEM_PYTHON_BUILD_DIR}/base_roughness/${f} COPYONLY)
endforeach()
# The installed package finds the installed data from its own location.
file(RELATIVE_PATH dem_data_from_package "/prefix/${DEM_PYTHON_INSTALL_DIR}/base_roughness" "/prefix/${DEM_INSTALL_DATADIR}")
file(WRITE ${DEM_PYTHON_BUILD_DIR}/base_roughness/_location.py
     "# The build tree's package: the library's own rule finds the data.\nDATA_RELATIVE = None\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/installed_location.py
     "# Written by the install: the data directory relative to this package.\nDATA_RELATIVE = \"${dem_data_from_package}\"\n")

install(TARGETS _core LIBRARY DESTINATION ${DEM_PYTHON_INSTALL_DIR}/base_roughness)
foreach(f ${dem_python_files})
  install(FILES base_roughness/${f} DESTINATION ${DEM_PYTHON_INSTALL_DIR}/base_roughness)
endforeach()
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/installed_location.py DESTINATION ${DEM_PYTHON_INSTALL_DIR}/base_roughness
        RENAME _location.py)
