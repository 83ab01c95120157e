# Fuzz targets for the parsers. Each target is one LLVMFuzzerTestOneInput, built twice over:
# - TARGET_replay, with a deterministic mutation driver (mutation_driver.cpp): the CTest test
#   of the regular build (label "fuzz"), and the seed writer of libFuzzer's campaigns;
# - TARGET, a libFuzzer program, with CS_LIBFUZZER (clang, CS_SANITIZE; CI's sanitizer build):
#   there the CTest test is a libFuzzer campaign of CS_FUZZ_SECONDS on the target's seeds
#   (fuzz/run-campaign), and scripts/fuzz runs long ones.
set(CS_FUZZ_SECONDS 8 CACHE STRING "Seconds of libFuzzer per target in CTest (CS_LIBFUZZER)")

function(cs_fuzz_target name source iterations)
  add_executable(${name}_replay ${source} mutation_driver.cpp)
  target_link_libraries(${name}_replay PRIVATE ${ARGN})
  cs_set_warnings(${name}_replay)
  if(CS_LIBFUZZER)
    add_executable(${name} ${source})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name} PRIVATE ${ARGN})
    cs_set_warnings(${name})
    add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run-campaign $<TARGET_FILE:${name}>
             $<TARGET_FILE:${name}_replay> ${CS_FUZZ_SECONDS} ${CMAKE_CURRENT_BINARY_DIR}/campaign-${name})
    # libFuzzer's time limit, plus the seeds it runs first and one slow input to finish.
    set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 300)
  else()
    add_test(NAME ${name} COMMAND ${name}_replay ${iterations})
    set_tests_properties(${name} PROPERTIES LABELS fuzz)
  endif()
endfunction()

cs_fuzz_target(preset_json_fuzz preset_json_fuzz.cpp 4000 cs::io)
cs_fuzz_target(camera_json_fuzz camera_json_fuzz.cpp 4000 cs::io)
cs_fuzz_target(npy_fuzz npy_fuzz.cpp 4000 cs::io)
cs_fuzz_target(grid_fuzz grid_fuzz.cpp 6000 cs::io)
cs_fuzz_target(stl_fuzz stl_fuzz.cpp 3000 cs::io)
cs_fuzz_target(volume_fuzz volume_fuzz.cpp 3000 cs::io nifti::nifti)
cs_fuzz_target(ply_fuzz ply_fuzz.cpp 4000 cs::io)
# Each input that reaches assimp forks a reader (about 25 ms): fewer of them.
cs_fuzz_target(mesh_fuzz mesh_fuzz.cpp 200 cs::io)
cs_fuzz_target(text_inputs_fuzz text_inputs_fuzz.cpp 4000 cs::io cs::study)
if(TARGET cs::cad)
  # Each input is read, tessellated and measured: fewer of them. A hang fails by timeout.
  cs_fuzz_target(brep_fuzz brep_fuzz.cpp 400 cs::cad)
  set_tests_properties(brep_fuzz PROPERTIES TIMEOUT 300)  # each input is slow
endif()
if(TARGET cs::ugrid)
  # VTK parses each input: fewer of them.
  cs_fuzz_target(ugrid_fuzz ugrid_fuzz.cpp 600 cs::ugrid)
  set_tests_properties(ugrid_fuzz PROPERTIES TIMEOUT 300)
endif()
