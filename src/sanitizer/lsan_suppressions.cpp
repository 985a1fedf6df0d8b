// LeakSanitizer's default suppressions for sanitizer builds (UNFURL_SANITIZE): linked into every
// executable, so any run of a test, the CLI or the viewer under ASan reads them without LSAN_OPTIONS.
// Only leaks whose whole stack lies inside a system library belong here, each with its reason.
extern "C" const char* __lsan_default_suppressions();  // NOLINT: the name LeakSanitizer looks up

extern "C" const char* __lsan_default_suppressions() {
  // fontconfig keeps its config and pattern cache for the life of the process (cairo's toy text API
  // loads it for the pattern writers' labels); FcFini would free it, but only the process owner may
  // call it, and the library never does.
  return "leak:libfontconfig.so\n";
}
