// Compiled into every executable of a sanitizer build (RGESO_SANITIZE): the defaults
// the sanitizer run-times read before ASAN_OPTIONS / UBSAN_OPTIONS (which still
// override them). A finding exits with status 86, which the CLI never uses (0-3), so a
// CLI test expecting exit 1 cannot take a finding for a verdict; LeakSanitizer is on.
extern "C" {
__attribute__((visibility("default"), used)) const char* __asan_default_options() {
  return "exitcode=86:detect_leaks=1:detect_stack_use_after_return=1:check_initialization_order=1";
}
__attribute__((visibility("default"), used)) const char* __ubsan_default_options() {
  return "exitcode=86:print_stacktrace=1:halt_on_error=1";
}
}
