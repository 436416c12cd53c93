// LeakSanitizer reads this hook at start-up. OpenImageIO 2.4's PNG reader leaks its error text
// when libpng aborts a truncated file (reproduced with OIIO alone, without our code), so those
// allocations are not ours to fix; everything else still counts.
extern "C" const char* __lsan_default_suppressions() {
    return "leak:OpenImageIO_v2_4::ImageInput::geterror\n";
}
