# Catch2 v2 test executables, one per folder under tests/unit and tests/verification,
# mirroring src/. Test cases are registered individually with ctest.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(hygear_catch_main OBJECT catch_main.cpp)
target_link_libraries(hygear_catch_main PUBLIC Catch2::Catch2)

# Paths the tests need (cases, the CLI binary) come in as compile definitions.
set(_test_defs HYGEAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
               HYGEAR_CLI="$<TARGET_FILE:hygear>")

# Unity builds (HYGEAR_UNITY): these files' own case texts and constants share names with a
# neighbour's (kCase, kBaseline, solid_ring, ...), so each compiles on its own.
set(hygear_own_translation_unit
    cli/input_errors/test_bad_shaft_input.cpp cli/input_errors/test_check_rejects.cpp
    cli/input_errors/test_odd_inputs.cpp cli/resonance/test_design_factors_cli.cpp
    cli/resonance/test_interference_cli.cpp cli/transient/test_run_up_cli.cpp
    cli/transient/test_transient_options.cpp unit/modal/test_slepc_eigen.cpp
    verification/ring/test_ring_coupled.cpp
    verification/ring/test_solid_rim_coupled.cpp verification/shafts/test_supports.cpp)

function(hygear_test_dir kind dir)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/${dir}/*.cpp)
  if(NOT _src)
    return()
  endif()
  foreach(_own ${hygear_own_translation_unit})
    set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/${_own}
                                PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  endforeach()
  set(_name test_${kind}_${dir})
  add_executable(${_name} ${_src} $<TARGET_OBJECTS:hygear_catch_main>)
  target_link_libraries(${_name} PRIVATE hygear_analyses Catch2::Catch2)
  target_include_directories(${_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${_name} PRIVATE ${_test_defs})
  add_dependencies(${_name} hygear)
  set(_timeout 1500)  # ctest's default
  if(DEFINED hygear_test_timeout_${kind}_${dir})
    set(_timeout ${hygear_test_timeout_${kind}_${dir}})
  endif()
  # A folder starts MPI when a test names PETSc, SLEPc or sweep --mpi, or loops over
  # linsolve::solver_names() (which holds petsc).
  set(_starts_mpi OFF)
  foreach(_file ${_src})
    file(READ ${_file} _text)
    if(_text MATCHES "solver_names\\(\\)|petsc|slepc|--mpi")
      set(_starts_mpi ON)
    endif()
  endforeach()
  set(_env)
  if(HYGEAR_SANITIZE AND HYGEAR_USE_PETSC AND _starts_mpi)
    # These start MPI (the petsc solver, sweep --mpi). OpenMPI keeps its start-up allocations
    # to the end; tests/lsan.supp names its libraries, which only LeakSanitizer's slow unwinder
    # reaches through libc's frames (the fast one stops there and reports them as leaks).
    set(_env ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:fast_unwind_on_malloc=0")
  endif()
  catch_discover_tests(${_name} TEST_PREFIX "${kind}/${dir}: "
                       WORKING_DIRECTORY ${PROJECT_BINARY_DIR} PROPERTIES TIMEOUT ${_timeout}
                       ${_env})
endfunction()

# Per-folder ctest timeouts [s]. unit/io reads 100 000 bodies: about 15 s when reading is linear
# (55 s with the sanitizers), 90 s or more if a quadratic name look-up comes back (issue 8,
# item 8) - a loose guard, not a benchmark (tests/benchmarks/bench_reader.sh).
set(hygear_test_timeout_unit_io 60)
if(HYGEAR_SANITIZE)
  set(hygear_test_timeout_unit_io 240)
endif()

foreach(kind unit verification cli)
  file(GLOB _dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/${kind}
       CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/*)
  foreach(d ${_dirs})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/${d})
      hygear_test_dir(${kind} ${d})
    endif()
  endforeach()
endforeach()
if(NOT HYGEAR_SANITIZE)  # benchmarks: built, not registered with ctest (timing is meaningless
  add_subdirectory(benchmarks)  # under the sanitizers, and CI's sanitizer build saves the link)
endif()
# The paper's studies, reduced (label "study"; Debian's python3 with matplotlib).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/studies/CMakeLists.txt)
  add_subdirectory(studies)
endif()
# The bundled plane-stress and 3-D ring meshes (meshes/*-ring-2d.msh, *-ring-3d.msh) pass
# `check` with their cases.
# 25 000-DOF rims: label "heavy", left out of the sanitizer pass, whose lighter plane-stress
# tests (tests/verification/ring, tests/cli/input_errors) run the same code.
foreach(_case wtg-1.5mw grc-750kw)
  add_test(NAME cases/plane-stress-rim:${_case}
           COMMAND $<TARGET_FILE:hygear> check ${PROJECT_SOURCE_DIR}/cases/${_case} --ring fe
                   --set flexible_rings.0.rim=plane_stress --quiet)
  set_tests_properties(cases/plane-stress-rim:${_case} PROPERTIES LABELS heavy TIMEOUT 600)
  # And the 3-D rims (meshes/*-ring-3d.msh, 84 000 DOFs).
  add_test(NAME cases/solid-rim:${_case}
           COMMAND $<TARGET_FILE:hygear> check ${PROJECT_SOURCE_DIR}/cases/${_case} --ring fe
                   --set flexible_rings.0.rim=solid --quiet)
  set_tests_properties(cases/solid-rim:${_case} PROPERTIES LABELS heavy TIMEOUT 600)
endforeach()
# The ParaView picture (label "paraview"): skipped unless scripts/get-paraview.sh has unpacked
# ParaView into HYGEAR_PARAVIEW_DIR.
set(HYGEAR_PARAVIEW_DIR ${PROJECT_SOURCE_DIR}/build/paraview CACHE PATH
    "ParaView unpacked by scripts/get-paraview.sh")
add_test(NAME paraview/render
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paraview/render_check.sh $<TARGET_FILE:hygear>
                 ${HYGEAR_PARAVIEW_DIR})
set_tests_properties(paraview/render PROPERTIES LABELS paraview SKIP_RETURN_CODE 77 TIMEOUT 300)
