#pragma once
// The order packet engines get camera rays in: screen tiles or consecutive rays (the Embree
// packet rows, and ours batch rows through OursEngine::SetImage).

namespace RaycastBench {
    // Calls cast(index) for every packet of K rays over `total` rays, index[k] the ray of lane k
    // or -1 for an unused lane. With `tiles` and `total` whole rows of a `width`-pixel image:
    // screen tiles 4 pixels wide and K / 4 high (4x2 for K = 8, 4x4 for K = 16), lanes outside the
    // image unused. Else K consecutive rays (for camera rays, K neighbouring pixels of one row; a
    // row whose width is not a multiple of K shares its last packet with the next row).
    template <int K, class Cast>
    void ForEachPacket(long total, long width, bool tiles, Cast&& cast) {
        long index[K];
        if (tiles && width > 0 && total % width == 0) {
            constexpr long tw = 4, th = K / 4;
            const long h = total / width;
            for (long y0 = 0; y0 < h; y0 += th) {
                for (long x0 = 0; x0 < width; x0 += tw) {
                    for (int k = 0; k < K; ++k) {
                        const long x = x0 + k % tw, y = y0 + k / tw;
                        index[k] = x < width && y < h ? y * width + x : -1;
                    }
                    cast(index);
                }
            }
            return;
        }
        for (long base = 0; base < total; base += K) {
            for (int k = 0; k < K; ++k) {
                index[k] = base + k < total ? base + k : -1;
            }
            cast(index);
        }
    }

    // Calls visit(index) for every pixel of a `width`-pixel image of `total` pixels (whole rows) in
    // the order GameWorld::RaycastPixels casts them: 8x8 tiles, row after row of tiles, each as
    // four 4x4 quads in row order, pixels outside the image skipped.
    template <class Visit>
    void ForEachTiledPixel(long total, long width, Visit&& visit) {
        const long h = total / width;
        for (long ty = 0; ty < h; ty += 8) {
            for (long tx = 0; tx < width; tx += 8) {
                for (long qy = ty; qy < ty + 8 && qy < h; qy += 4) {
                    for (long qx = tx; qx < tx + 8 && qx < width; qx += 4) {
                        for (long y = qy; y < qy + 4 && y < h; ++y) {
                            for (long x = qx; x < qx + 4 && x < width; ++x) {
                                visit(y * width + x);
                            }
                        }
                    }
                }
            }
        }
    }
}
