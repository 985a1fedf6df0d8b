// LeakSanitizer's default suppressions for sanitizer builds (UNFURL_SANITIZE): linked into every
// executable, so any run of a test, the CLI or the viewer under ASan reads them without LSAN_OPTIONS.
// Only leaks whose whole stack lies inside a system library belong here, each with its reason.
extern "C" const char* __lsan_default_suppressions();  // NOLINT: the name LeakSanitizer looks up

extern "C" const char* __lsan_default_suppressions() {
  // fontconfig keeps its config and pattern cache for the life of the process (cairo's toy text API
  // loads it for the pattern writers' labels); FcFini would free it, but only the process owner may
  // call it, and the library never does.
  // Open CASCADE (unfurl_cad, the STEP and IGES readers and the tests' writers): its data-exchange
  // sessions keep process-long static state (the XSControl work session and its IFSelect editors,
  // the STEP writer's cached directions) allocated through its own allocator and never freed. The
  // stacks LeakSanitizer records end inside Open CASCADE (its libraries have no frame pointers, so
  // they show only Open CASCADE's frames): Standard_MMgrRaw is the allocator itself.
  return "leak:libfontconfig.so\n"
         "leak:Standard_MMgrRaw::Allocate\n"
         "leak:Standard_MMgrRaw::Reallocate\n"
         "leak:IFSelect_Editor::IFSelect_Editor\n"
         "leak:GeomToStep_MakeDirection::GeomToStep_MakeDirection\n";
}
