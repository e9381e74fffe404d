// Preloaded into every process of the asan test preset: makes dlclose() a no-op. The Vulkan
// loader unloads the driver and the validation layer when the instance is destroyed, and leaks
// LeakSanitizer then finds in them at exit could not be attributed to a library (so not be
// suppressed by lsan.supp). Kept loaded, they can.
extern "C" int dlclose(void*) {
    return 0;
}
