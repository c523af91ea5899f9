// The viewer's script (web/build.mjs's output), linked into the library as
// read-only data: the page writer inlines it into every page, so a page
// needs nothing but itself.
#ifndef TELECOSIM_VIEW_BUNDLE
#error "TELECOSIM_VIEW_BUNDLE (the bundled script's path) is set by web/CMakeLists.txt"
#endif

__asm__(
    ".section .rodata\n"
    ".global telecosim_view_bundle_begin\n"
    ".hidden telecosim_view_bundle_begin\n"
    ".global telecosim_view_bundle_end\n"
    ".hidden telecosim_view_bundle_end\n"
    "telecosim_view_bundle_begin:\n"
    ".incbin \"" TELECOSIM_VIEW_BUNDLE
    "\"\n"
    "telecosim_view_bundle_end:\n"
    ".byte 0\n"
    ".previous\n");
