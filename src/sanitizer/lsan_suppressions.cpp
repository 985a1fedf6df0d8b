// LeakSanitizer's default suppressions for sanitizer builds (UNFURL_SANITIZE): linked into every
// executable, so any run of a test, the CLI or the viewer under ASan reads them without LSAN_OPTIONS.
// Only leaks whose whole stack lies inside a system library belong here, each with its reason.
extern "C" const char* __lsan_default_suppressions();  // NOLINT: the names LeakSanitizer looks up
extern "C" const char* __lsan_default_options();

// Suppressed leaks are not listed at exit, so an error stays one line (the CLI tests check that).
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }

extern "C" const char* __lsan_default_suppressions() {
  // fontconfig keeps its config and pattern cache for the life of the process (cairo's toy text API
  // loads it for the pattern writers' labels); FcFini would free it, but only the process owner may
  // call it, and the library never does.
  //
  // Mesa 22.3's OSMesa never frees the framebuffer wrapper that OSMesaMakeCurrent creates for a client
  // buffer (480 bytes in 5 allocations per context, all inside libOSMesa.so.8), even after
  // OSMesaDestroyContext; the render, CLI and viewer tests create such contexts. The viewer needs no
  // entry: src/viewer/keep_libraries_loaded.h keeps libGL and the Mesa driver resident in sanitizer
  // builds, so their dlclose at exit leaves no unsymbolisable stacks.
  //
  // Open CASCADE (unfurl_cad, the STEP and IGES readers and the tests' writers): its data-exchange
  // sessions keep process-long static state (the XSControl work session and its IFSelect editors,
  // the STEP writer's cached directions) allocated through its own allocator and never freed. The
  // stacks LeakSanitizer records end inside Open CASCADE (its libraries have no frame pointers, so
  // they show only Open CASCADE's frames): Standard_MMgrRaw is the allocator itself.
  //
  // To see what is suppressed: LSAN_OPTIONS=print_suppressions=1 (it overrides the default above).
  return "leak:libfontconfig.so\n"
         "leak:libOSMesa.so\n"
         "leak:Standard_MMgrRaw::Allocate\n"
         "leak:Standard_MMgrRaw::Reallocate\n"
         "leak:IFSelect_Editor::IFSelect_Editor\n"
         "leak:GeomToStep_MakeDirection::GeomToStep_MakeDirection\n";
}
