/* Preloaded by .ci/sanitize: dlclose does nothing, so the libraries the Vulkan loader opens
   (lavapipe, LLVM) stay mapped until exit. LeakSanitizer runs at exit; an allocation made by
   a library that was already unloaded has no module to name, so .ci/lsan.supp's
   library-name suppressions cannot match it and it is reported as a leak of "<unknown
   module>" (112 bytes in 2 allocations from the graphics path, every run). Kept loaded, the
   same allocations are attributed to the driver library and suppressed by name, and a leak
   in brdfgen's own code is still reported. */
int dlclose(void* handle) {
  (void)handle;
  return 0;
}
