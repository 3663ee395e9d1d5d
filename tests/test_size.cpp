// The command line's "WxH" sizes and "X,Y" pixels (util/size.h): what each accepts and refuses.
#include <gtest/gtest.h>

#include "util/error.h"
#include "util/size.h"

namespace shadelab {
namespace {

TEST(Size, ReadsWidthAndHeight) {
    uint32_t w = 0, h = 0;
    parse_size("512x384", w, h);
    EXPECT_EQ(w, 512u);
    EXPECT_EQ(h, 384u);
    parse_size("999999999x1", w, h);
    EXPECT_EQ(w, 999999999u);
    EXPECT_EQ(h, 1u);
    parse_size("007x08", w, h);
    EXPECT_EQ(w, 7u);
    EXPECT_EQ(h, 8u);
}

TEST(Size, RefusesAnythingButTwoRunsOfDigits) {
    uint32_t w = 0, h = 0;
    for (const char* text : {"", "x", "512", "512x", "x512", "512x384x2", "512X384", " 512x384", "512x384 ", "+512x384",
                             "-512x384", "512x3.5", "1e3x512", "1000000000x1", "512,384", "0x10"})
        EXPECT_THROW(parse_size(text, w, h), InputError) << '"' << text << '"';
    try {
        parse_size("12x", w, h);
        ADD_FAILURE() << "12x read as a size";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "--size 12x: expected WxH, for example 512x512");
    }
}

TEST(Pixel, ReadsAPixelInsideTheImage) {
    int x = -1, y = -1;
    parse_pixel("--probe", "0,0", 64, 32, x, y);
    EXPECT_EQ(x, 0);
    EXPECT_EQ(y, 0);
    parse_pixel("--probe", "63,31", 64, 32, x, y);
    EXPECT_EQ(x, 63);
    EXPECT_EQ(y, 31);
}

TEST(Pixel, RefusesMalformedAndOutside) {
    int x = 0, y = 0;
    for (const char* text : {"", "1", "1,", ",1", "1,2,3", "1x2", "-1,2", "1, 2"})
        EXPECT_THROW(parse_pixel("--probe", text, 64, 32, x, y), InputError) << '"' << text << '"';
    try {
        parse_pixel("--probe", "64,0", 64, 32, x, y);
        ADD_FAILURE() << "a pixel outside the image";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "--probe 64,0: outside the 64x32 image");
    }
    EXPECT_THROW(parse_pixel("--probe", "0,32", 64, 32, x, y), InputError);
}

} // namespace
} // namespace shadelab
