// Compares two PNGs channel by channel, for the viewer's screenshot tests.
//   png_compare A.png B.png [--max-diff N] [--region X Y W H] [--expect-differ]
// Within the region (default: the whole picture) every channel must be within N (default 2) of the
// other picture's, or, with --expect-differ, at least one channel must differ by more than N.
// Prints the largest difference, how many pixels exceed N, and where the first one is.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <stb_image.h>

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: png_compare A.png B.png [--max-diff N] [--region X Y W H] [--expect-differ]\n");
        return 2;
    }
    int max_diff = 2;
    int rx = 0, ry = 0, rw = -1, rh = -1;
    bool expect_differ = false;
    for (int i = 3; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--max-diff") && i + 1 < argc) max_diff = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--region") && i + 4 < argc) {
            rx = std::atoi(argv[++i]); ry = std::atoi(argv[++i]); rw = std::atoi(argv[++i]); rh = std::atoi(argv[++i]);
        } else if (!std::strcmp(argv[i], "--expect-differ")) expect_differ = true;
        else { std::fprintf(stderr, "png_compare: unknown argument %s\n", argv[i]); return 2; }
    }
    int wa, ha, wb, hb, n;
    unsigned char* a = stbi_load(argv[1], &wa, &ha, &n, 4);
    if (!a) { std::printf("reference missing: %s cannot be read\n", argv[1]); return 1; }
    unsigned char* b = stbi_load(argv[2], &wb, &hb, &n, 4);
    if (!b) { std::printf("picture missing: %s cannot be read\n", argv[2]); return 1; }
    if (wa != wb || ha != hb) { std::printf("sizes differ: %dx%d and %dx%d\n", wa, ha, wb, hb); return 1; }
    if (rw < 0) rw = wa - rx;
    if (rh < 0) rh = ha - ry;
    if (rx < 0 || ry < 0 || rx + rw > wa || ry + rh > ha) { std::printf("region outside the picture\n"); return 1; }
    int largest = 0;
    long failing = 0;
    int fx = -1, fy = -1;
    for (int y = ry; y < ry + rh; ++y)
        for (int x = rx; x < rx + rw; ++x) {
            int d = 0;
            for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a[(y * wa + x) * 4 + c]) - int(b[(y * wa + x) * 4 + c])));
            largest = std::max(largest, d);
            if (d > max_diff) {
                if (failing++ == 0) fx = x, fy = y;
            }
        }
    std::printf("%s vs %s, region %d,%d %dx%d: largest difference %d/255, %ld pixels over %d", argv[1], argv[2], rx, ry, rw,
                rh, largest, failing, max_diff);
    if (failing) std::printf(", first at (%d, %d)", fx, fy);
    std::printf("\n");
    stbi_image_free(a);
    stbi_image_free(b);
    if (expect_differ) return failing > 0 ? 0 : 1;
    return failing == 0 ? 0 : 1;
}
