# Fuzz targets of the journal's readers (ctest -L long runs them for a bounded
# time). With clang and C3D_BUILD_FUZZERS=ON they are libFuzzer binaries with
# AddressSanitizer and UBSan over the journal code; otherwise each target is
# linked with corpus_driver.cpp, which runs the corpus and seeded mutations.
option(C3D_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)

set(C3D_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(C3D_FUZZ_TARGETS fuzz_session_jsonl fuzz_sqlite_open)
set(C3D_FUZZ_CORPUS_fuzz_session_jsonl session_jsonl)
set(C3D_FUZZ_CORPUS_fuzz_sqlite_open sqlite_open)

if(C3D_BUILD_FUZZERS AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # The journal and its SQLite wrapper are instrumented (the rest of core is
  # not needed); whatever links them gets the sanitizers' runtimes.
  foreach(lib c3d_journal c3d_sqlite)
    target_compile_options(${lib} PRIVATE -fsanitize=address,undefined -fsanitize=fuzzer-no-link)
    target_link_options(${lib} INTERFACE -fsanitize=address,undefined)
  endforeach()
  foreach(t ${C3D_FUZZ_TARGETS})
    add_executable(${t} ${t}.cpp)
    target_compile_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${t} PRIVATE c3d::journal)
    # New inputs go to a corpus in the build tree; the seeds stay untouched.
    set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus_${t})
    file(MAKE_DIRECTORY ${work})
    add_test(NAME ${t} COMMAND ${t} -max_total_time=60 -timeout=10 -rss_limit_mb=2048
                               ${work} ${C3D_FUZZ_CORPUS}/${C3D_FUZZ_CORPUS_${t}})
    set_tests_properties(${t} PROPERTIES LABELS long TIMEOUT 300)
  endforeach()
else()
  if(C3D_BUILD_FUZZERS)
    message(WARNING "C3D_BUILD_FUZZERS needs clang's libFuzzer; the fuzz targets are built as corpus drivers")
  endif()
  foreach(t ${C3D_FUZZ_TARGETS})
    c3d_add_executable(${t} ${t}.cpp corpus_driver.cpp)
    target_link_libraries(${t} PRIVATE c3d::journal)
    add_test(NAME ${t} COMMAND ${t} --mutations 50000 --seed 1
                               ${C3D_FUZZ_CORPUS}/${C3D_FUZZ_CORPUS_${t}})
    set_tests_properties(${t} PROPERTIES LABELS long TIMEOUT 600)
  endforeach()
endif()
