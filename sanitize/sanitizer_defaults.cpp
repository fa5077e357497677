// Default options of the sanitizer runtimes, linked into every executable of the sanitize
// flavour (PBX_SANITIZE=ON). Built in rather than set in the environment so that ctest, gtest's
// test discovery during the build, mpirun and a hand-run binary all behave the same; the
// ASAN_OPTIONS, UBSAN_OPTIONS and LSAN_OPTIONS environment variables still override them.
#ifndef PBX_LSAN_SUPPRESSIONS
#error "PBX_LSAN_SUPPRESSIONS must name sanitize/lsan.supp"
#endif

extern "C" {

// Any report ends the process with a non-zero status, so a test that triggers one fails.
// Leak stacks are unwound in full (not by frame pointers, which Debian's libraries omit): Open
// MPI allocates from components it has unloaded by exit, so only the deeper frames name a
// library that lsan.supp can match. It costs little here: the kernels do not allocate.
const char* __asan_default_options() { return "halt_on_error=1:detect_leaks=1:fast_unwind_on_malloc=0"; }

const char* __ubsan_default_options() { return "print_stacktrace=1:halt_on_error=1"; }

// Leaks inside Open MPI and the libraries it uses (one-time allocations never freed) are
// suppressed by library name in that file; pbxshock's own leaks are still reported. The table
// of suppressions used is not printed: tests count the lines a failing run prints.
const char* __lsan_default_options() { return "print_suppressions=0:suppressions=" PBX_LSAN_SUPPRESSIONS; }

}
