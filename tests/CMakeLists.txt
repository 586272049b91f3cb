# satforge tests: one Catch2 executable per layer (tests/unit/<layer>/*.cpp), one for the
# validation tests against published values (tests/validation/*.cpp), pytest suites for the
# Python module and the CLI, the installed-tree consumer, and every case in cases/.
find_package(Catch2 2.13 REQUIRED)
include(Catch)

function(satforge_add_catch_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE satforge::satforge Catch2::Catch2WithMain satforge_warnings)
  target_compile_definitions(${name} PRIVATE
    SATFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SATFORGE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES ENVIRONMENT "SATFORGE_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
endfunction()

file(GLOB layer_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(dir IN LISTS layer_dirs)
  if(IS_DIRECTORY ${dir})
    get_filename_component(layer ${dir} NAME)
    file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(sources)
      satforge_add_catch_test(test_${layer} ${sources})
    endif()
  endif()
endforeach()

file(GLOB validation_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validation/*.cpp)
if(validation_sources)
  satforge_add_catch_test(test_validation ${validation_sources})
endif()

# --- Python: pytest against the build tree's module, and the CLI driven from pytest ------------
find_package(Python 3.9 COMPONENTS Interpreter REQUIRED)
set(satforge_pytest_env
  "SATFORGE_DATA_DIR=${PROJECT_SOURCE_DIR}/data"
  "SATFORGE_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "PYTHONDONTWRITEBYTECODE=1")
if(SATFORGE_BUILD_PYTHON)
  add_test(NAME python COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;${satforge_pytest_env}")
endif()
if(SATFORGE_BUILD_APPS)
  add_test(NAME cli COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/cli)
  set_tests_properties(cli PROPERTIES ENVIRONMENT
    "SATFORGE_CLI=$<TARGET_FILE:satforge_cli>;${satforge_pytest_env}")

  # Every case in cases/ validates and runs, and its report files match its committed golden
  # (tests/golden/README.md): case-golden:<name> reads the output of case-run:<name> (a fixture).
  file(GLOB case_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/*.yaml)
  foreach(case_file IN LISTS case_files)
    get_filename_component(case_name ${case_file} NAME_WE)
    set(case_output ${CMAKE_CURRENT_BINARY_DIR}/case-output/${case_name})
    add_test(NAME case-validate:${case_name} COMMAND satforge_cli validate ${case_file})
    add_test(NAME case-run:${case_name}
      COMMAND satforge_cli run ${case_file} --out ${case_output} --format all --force)
    set_tests_properties(case-validate:${case_name} case-run:${case_name} PROPERTIES
      ENVIRONMENT "SATFORGE_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
    add_test(NAME case-golden:${case_name}
      COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/golden/compare_summary.py
              --case ${case_name} --output ${case_output} --source-dir ${PROJECT_SOURCE_DIR})
    set_tests_properties(case-run:${case_name} PROPERTIES FIXTURES_SETUP case-output:${case_name})
    set_tests_properties(case-golden:${case_name} PROPERTIES FIXTURES_REQUIRED case-output:${case_name}
      ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()

# --- find_package(satforge) from an installed tree ----------------------------------------------
set(consumer_prefix ${CMAKE_CURRENT_BINARY_DIR}/consumer/install)
add_test(NAME consumer-install
  COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${consumer_prefix})
add_test(NAME consumer-build
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/consumer
          ${CMAKE_CURRENT_BINARY_DIR}/consumer/build
          --build-generator ${CMAKE_GENERATOR}
          --build-options -DCMAKE_PREFIX_PATH=${consumer_prefix} -DCMAKE_BUILD_TYPE=Release
          --test-command satforge_consumer)
set_tests_properties(consumer-install PROPERTIES FIXTURES_SETUP satforge_installed)
set_tests_properties(consumer-build PROPERTIES FIXTURES_REQUIRED satforge_installed
  ENVIRONMENT "SATFORGE_DATA_DIR=${consumer_prefix}/share/satforge")
