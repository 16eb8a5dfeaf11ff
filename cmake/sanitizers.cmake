# SWARMNAV_SANITIZE=address: AddressSanitizer + UndefinedBehaviorSanitizer, the first report
# aborts the program (a test that trips one fails); =thread: ThreadSanitizer. Both keep frame
# pointers for readable stacks; the optimisation level stays that of the build type.
if(SWARMNAV_SANITIZE STREQUAL "address")
  set(swarmnav_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=all)
elseif(SWARMNAV_SANITIZE STREQUAL "thread")
  set(swarmnav_sanitize_flags -fsanitize=thread)
elseif(NOT SWARMNAV_SANITIZE STREQUAL "")
  message(FATAL_ERROR "SWARMNAV_SANITIZE must be address, thread or empty (got '${SWARMNAV_SANITIZE}')")
endif()
if(swarmnav_sanitize_flags)
  add_compile_options(${swarmnav_sanitize_flags} -fno-omit-frame-pointer)
  add_link_options(${swarmnav_sanitize_flags})
  message(STATUS "swarmnav: sanitizers ${swarmnav_sanitize_flags}")
endif()

# SWARMNAV_FUZZ: every target instrumented for libFuzzer's coverage, with ASan + UBSan; the fuzz
# targets themselves link the fuzzer (tests/fuzz/CMakeLists.txt)
if(SWARMNAV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SWARMNAV_FUZZ needs clang (CXX=clang++; libFuzzer is in Debian's libclang-rt-14-dev)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
