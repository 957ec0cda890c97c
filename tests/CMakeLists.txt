# One Catch2 executable per layer; each directory adds its own with packbed_add_test_suite.
function(packbed_add_test_suite name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_executable(${name} ${PROJECT_SOURCE_DIR}/tests/catch_main.cpp ${sources})
  target_link_libraries(${name} PRIVATE Catch2::Catch2 packbed_warnings ${ARGN})
  target_compile_definitions(${name} PRIVATE PACKBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PACKBED_BINARY="$<TARGET_FILE:packbed>")
  add_dependencies(${name} packbed)  # end-to-end tests run the real binary
  # Passive OpenMP waiting: ctest -j2 runs two threaded tests side by side, and spinning threads
  # would then starve each other at every barrier (a 20 s test took 7 min that way).
  catch_discover_tests(${name} TEST_SPEC "~[slow]" PROPERTIES TIMEOUT 600 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
endfunction()

foreach(suite core geometry porosity report drop dem rigid app)
  file(GLOB has_sources ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/*.cpp)
  if(has_sources)
    add_subdirectory(${suite})
  endif()
endforeach()
