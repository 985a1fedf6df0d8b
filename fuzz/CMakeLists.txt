# libFuzzer targets of the mesh readers (fuzz/README.md). Built only with -DUNFURL_FUZZ=ON and clang:
# the readers' sources are compiled again, with the fuzzing and sanitizer flags, into unfurl_fuzz_io,
# together with an instrumented copy of tinygltf's implementation (so its branches guide the fuzzer and
# its memory errors are caught); the normal build and Debian's libtinygltf.so are untouched.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "UNFURL_FUZZ=ON needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang, or use fuzz/run.sh")
endif()

set(UNFURL_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)

include(${PROJECT_SOURCE_DIR}/src/core/io/reader_sources.cmake)
list(TRANSFORM UNFURL_READER_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/src/core/)
add_library(unfurl_fuzz_io STATIC ${UNFURL_READER_SOURCES})
target_include_directories(unfurl_fuzz_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(unfurl_fuzz_io PUBLIC Eigen3::Eigen unfurl_fuzz_tinygltf nlohmann_json::nlohmann_json)
target_compile_options(unfurl_fuzz_io PRIVATE ${UNFURL_WARNINGS})
target_compile_options(unfurl_fuzz_io PUBLIC ${UNFURL_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
target_link_options(unfurl_fuzz_io PUBLIC -fsanitize=address,undefined)

# Third-party code: no -Werror.
add_library(unfurl_fuzz_tinygltf STATIC tinygltf_impl.cpp)
target_link_libraries(unfurl_fuzz_tinygltf PUBLIC nlohmann_json::nlohmann_json)
# Every translation unit of this build sees tinygltf without its stb image callbacks (same Model layout).
target_compile_definitions(unfurl_fuzz_tinygltf PUBLIC TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE)
target_compile_options(unfurl_fuzz_tinygltf PRIVATE ${UNFURL_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)

foreach(format obj off gltf glb stl ply)
  add_executable(fuzz_${format} fuzz_${format}.cpp)
  target_link_libraries(fuzz_${format} PRIVATE unfurl_fuzz_io)
  target_compile_options(fuzz_${format} PRIVATE ${UNFURL_WARNINGS})
  target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer)
endforeach()
