# The Python module `import raceway` (issue 18, docs/python.md). Included from the root
# CMakeLists.txt after the `raceway` library exists.
#
# The pure-Python package python/raceway/ (results and dataset readers, the Case class, plotting
# helpers) is always copied into the build tree and installed: `raceway report` and the sweep
# plots use it and must work without the compiled part. The compiled part, raceway/_raceway, is
# built when pybind11 (Debian pybind11-dev) and the Python headers are found, else skipped with a
# message. The interpreter is Debian's /usr/bin/python3 unless Python_EXECUTABLE is given, so
# that the module's ABI is that of the interpreter with numpy (another python3 may be first on
# PATH).
#
# Build tree: PYTHONPATH=<build>/python. Install: <prefix>/${RACEWAY_PYTHON_INSTALL_DIR}.
include_guard(GLOBAL)

option(RACEWAY_BUILD_PYTHON "Build the Python module (needs pybind11 and Python headers)" ON)
set(RACEWAY_PYTHON_INSTALL_DIR "lib/python3/dist-packages"
    CACHE STRING "Where `cmake --install` puts the raceway package, relative to the prefix")

set(RACEWAY_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/raceway)
file(GLOB RACEWAY_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/raceway/*.py)
set(RACEWAY_PYTHON_COPIES)
foreach(source ${RACEWAY_PYTHON_SOURCES})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${RACEWAY_PYTHON_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source}
                             ${RACEWAY_PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${source} VERBATIM)
  list(APPEND RACEWAY_PYTHON_COPIES ${RACEWAY_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(raceway_python_package ALL DEPENDS ${RACEWAY_PYTHON_COPIES})
install(FILES ${RACEWAY_PYTHON_SOURCES} DESTINATION ${RACEWAY_PYTHON_INSTALL_DIR}/raceway)

set(RACEWAY_PYTHON_MODULE OFF)
if(RACEWAY_BUILD_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.8 COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(Python_FOUND AND pybind11_FOUND)
    set(RACEWAY_PYTHON_MODULE ON)
  else()
    message(STATUS "raceway: Python module skipped (needs pybind11-dev and python3-dev: "
                   "bash scripts/setup.sh)")
  endif()
endif()

if(RACEWAY_PYTHON_MODULE)
  # The module is a shared object: the static library it links must be position-independent.
  set_target_properties(raceway PROPERTIES POSITION_INDEPENDENT_CODE ON)
  file(GLOB RACEWAY_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/src/*.cpp)
  pybind11_add_module(raceway_python MODULE ${RACEWAY_BINDING_SOURCES})
  set_target_properties(raceway_python PROPERTIES OUTPUT_NAME _raceway
                        LIBRARY_OUTPUT_DIRECTORY ${RACEWAY_PYTHON_PACKAGE_DIR}
                        UNITY_BUILD OFF)
  target_compile_options(raceway_python PRIVATE ${RACEWAY_WARNINGS})
  target_link_libraries(raceway_python PRIVATE raceway)
  add_dependencies(raceway_python raceway_python_package)
  install(TARGETS raceway_python LIBRARY DESTINATION ${RACEWAY_PYTHON_INSTALL_DIR}/raceway)
  message(STATUS "raceway: Python module with ${Python_EXECUTABLE} (PYTHONPATH=${CMAKE_BINARY_DIR}/python)")
endif()

# The pytest suite (tests/python, Debian python3-pytest) against this build: the module from
# <build>/python, the CLI it is compared with from $<TARGET_FILE:raceway_cli>. In a sanitizer
# build (RACEWAY_SANITIZE) the instrumented module is loaded into the uninstrumented interpreter
# with libasan and libubsan preloaded; leak detection is off for this test (the interpreter
# does not free everything at exit: the GoogleTest suite checks the library's leaks) and the
# RSS test is skipped (RACEWAY_SANITIZED: ASan's quarantine holds freed memory).
if(RACEWAY_PYTHON_MODULE AND RACEWAY_BUILD_TESTS)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy"
                  RESULT_VARIABLE RACEWAY_PYTEST_MISSING OUTPUT_QUIET ERROR_QUIET)
  if(RACEWAY_PYTEST_MISSING)
    message(STATUS "raceway: Python tests skipped (needs python3-pytest and python3-numpy)")
  else()
    enable_testing()
    set(RACEWAY_PYTEST_ENVIRONMENT
        "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
        "RACEWAY_CLI=$<TARGET_FILE:raceway_cli>"
        "RACEWAY_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}")
    if(RACEWAY_SANITIZE)
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                      OUTPUT_VARIABLE RACEWAY_LIBASAN OUTPUT_STRIP_TRAILING_WHITESPACE)
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so
                      OUTPUT_VARIABLE RACEWAY_LIBUBSAN OUTPUT_STRIP_TRAILING_WHITESPACE)
      list(APPEND RACEWAY_PYTEST_ENVIRONMENT
           "LD_PRELOAD=${RACEWAY_LIBASAN} ${RACEWAY_LIBUBSAN}"
           "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1"
           "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
           "RACEWAY_SANITIZED=1")
    endif()
    add_test(NAME Python.pytest
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/tests/python)
    set_tests_properties(Python.pytest PROPERTIES TIMEOUT 300
                         ENVIRONMENT "${RACEWAY_PYTEST_ENVIRONMENT}")
  endif()
endif()
