# The Python package `navbed`: the compiled core (navbed._core, src/python) and the Python
# layer (python/navbed/*.py), laid out together in the build tree's python/ folder, so that
#   PYTHONPATH=build/release/python /usr/bin/python3 -c "import navbed"
# works without installing; `cmake --install` puts the package into the site-packages of the
# Python it was built for (PREFIX/NAVBED_PYTHON_INSTALL_DIR; for Debian's python3 and the
# prefix /usr/local that is /usr/local/lib/python3.11/dist-packages).
set(NAVBED_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python/navbed)

# NO_EXTRAS: no link-time optimisation (GCC would warn about its serial jobs and the build
# would take longer); symbols stay hidden.
pybind11_add_module(navbed_python NO_EXTRAS
  ${PROJECT_SOURCE_DIR}/src/python/module.cpp
  ${PROJECT_SOURCE_DIR}/src/python/scenario_bindings.cpp
  ${PROJECT_SOURCE_DIR}/src/python/env_bindings.cpp)
set_target_properties(navbed_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${NAVBED_PYTHON_BUILD_DIR})
target_link_libraries(navbed_python PRIVATE navbed_episode navbed_options)
target_compile_definitions(navbed_python PRIVATE NAVBED_VERSION="${PROJECT_VERSION}")

file(GLOB NAVBED_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/navbed/*.py)
set(copied)
foreach(source ${NAVBED_PYTHON_SOURCES})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${NAVBED_PYTHON_BUILD_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${NAVBED_PYTHON_BUILD_DIR}/${name}
                     DEPENDS ${source})
  list(APPEND copied ${NAVBED_PYTHON_BUILD_DIR}/${name})
endforeach()
add_custom_target(navbed_python_files ALL DEPENDS ${copied})
add_dependencies(navbed_python navbed_python_files)

# Relative to the install prefix (so that cmake --install --prefix P honours P): where the
# Python's own platlib lies under the prefix (Debian's python3 and /usr/local:
# lib/python3.X/dist-packages), else lib/python3.X/site-packages (put PREFIX/... on PYTHONPATH).
if(NOT DEFINED NAVBED_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                  OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
  string(FIND "${platlib}" "${CMAKE_INSTALL_PREFIX}/" under)
  if(under EQUAL 0)
    file(RELATIVE_PATH NAVBED_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_PREFIX} ${platlib})
  else()
    set(NAVBED_PYTHON_INSTALL_DIR
        lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages)
  endif()
endif()
set(NAVBED_PYTHON_INSTALL_DIR ${NAVBED_PYTHON_INSTALL_DIR} CACHE STRING "Where cmake --install puts the navbed package")
install(TARGETS navbed_python LIBRARY DESTINATION ${NAVBED_PYTHON_INSTALL_DIR}/navbed)
install(FILES ${NAVBED_PYTHON_SOURCES} DESTINATION ${NAVBED_PYTHON_INSTALL_DIR}/navbed)
