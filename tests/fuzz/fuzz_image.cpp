// Textures and editable pages: TGA, PNG and JPG through the image decoder
// (selector byte picks the name's extension), refused or decoded to
// width * height RGBA texels with averages in range.
#include "fuzz/fuzz_target.h"

#include "image/image.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const char* const kExt[] = {"tga", "png", "jpg"};
    q3fuzz::Input in{data, size};
    const std::string name = std::string("textures/fuzz/t.") + kExt[in.takeByte() % 3];
    if (auto img = q3::decodeImage(in.rest(), name)) {
        if (img->rgba.size() != size_t(img->width) * size_t(img->height) * 4) __builtin_trap();
        if (!(img->averageAlpha >= 0 && img->averageAlpha <= 1)) __builtin_trap();
        (void)img->texelAt(0.25f, 0.75f);
    }
    return 0;
}
