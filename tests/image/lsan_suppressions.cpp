// LeakSanitizer reads this hook at start-up. OpenImageIO 2.4's readers leak their error text
// when a truncated file aborts them (seen with its PNG reader, reproduced with OIIO alone); PNG
// no longer goes through OIIO, but JPEG does, in the codec module. Not ours to fix; everything
// else still counts.
extern "C" const char* __lsan_default_suppressions() {
    return "leak:OpenImageIO_v2_4::ImageInput::geterror\n";
}
