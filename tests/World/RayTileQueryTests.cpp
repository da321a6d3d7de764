// The tile query (WorldBVH::ClosestTile: 8x8 screen tiles of camera rays walked as one packet,
// behind RaycastPixels and the batch's runs of 64) against RaycastClosest one ray at a time, on
// every instruction-set path, bit for bit.
#include "WorldRaycastPropertySupport.h"

#include "Camera.h"
#include "CollisionDetection.h"
#include "RayQueryPath.h"
#include "SphereVolume.h"

#include <gtest/gtest.h>

namespace RayTileQueryTests {
    using namespace WorldRaycastPropertySupport;
    using NCL::CSC8503::RayQueryPath;

    constexpr RayQueryPath AllPaths[] = {RayQueryPath::Baseline, RayQueryPath::AVX2, RayQueryPath::AVX512};

    // Reaches the world's structure, to ask it for one tile directly.
    struct TileWorld : RandomWorld {
        using RandomWorld::RandomWorld;
        struct Open : GameWorld {
            static const NCL::CSC8503::WorldBVH& Structure(const GameWorld& w) { return static_cast<const Open&>(w).accel; }
        };
    };

    struct RestorePath {
        RayQueryPath initial = NCL::CSC8503::ActiveRayQueryPath();
        ~RestorePath() { NCL::CSC8503::SetRayQueryPath(initial); }
    };

    // A rectangle of a 640x360 window (8 pixels span about 0.02 rad, so its tiles are coherent)
    // whose right and bottom edges cut tiles and quads (203 = 25 * 8 + 3, 117 = 14 * 8 + 5), over a
    // world with a main and a delta tree and an object tested by every ray; nearest hits, a
    // limited reach from inside, and filters.
    TEST(RayTileQuery, RaycastPixelsGivesRaycastClosestsAnswersBitForBit) {
        const RestorePath restore;
        TileWorld w(7301u, 1500);
        {
            RayCollision unused;
            w.world.RaycastClosest(Ray(Vector3(0, 0, 0), Vector3(1, 0, 0)), unused, RaycastSettings{});
            std::mt19937 rng(7302u);
            for (int i = 0; i < 40; ++i) {
                w.world.AddGameObject(Make(RandomRecipe(rng)));
            }
            // One that cannot be boxed (non-finite bounds): on the list every ray tests.
            GameObject* far = w.world.AddGameObject(Make(RandomRecipe(rng)));
            far->SetBoundingVolume(std::make_unique<NCL::CSC8503::SphereVolume>(1.0f));
            far->GetTransform().SetPosition(Vector3(3e38f, 0.0f, 0.0f));
        }
        const NCL::CSC8503::Camera camera(-10.0f, 20.0f, Vector3(12.0f, 15.0f, 45.0f));
        const NCL::Maths::Vector2 screen(640.0f, 360.0f);
        constexpr int x0 = 230, y0 = 120, width = 203, height = 117;
        int compared = 0, hits = 0;
        for (int variant = 0; variant < 3; ++variant) {
            const RaycastSettings settings = SettingsVariant(variant, w.world);
            for (RayQueryPath p : AllPaths) {
                if (!NCL::CSC8503::SetRayQueryPath(p)) {
                    continue;
                }
                const char* name = NCL::CSC8503::RayQueryPathName(p);
                std::vector<RayCollision> out(width * height + 1);
                std::vector<uint8_t> hit(width * height + 1, 2);
                w.world.RaycastPixels(camera, screen, x0, y0, width, height, out, hit, settings, 1);
                ASSERT_EQ(hit[width * height], 2) << "RaycastPixels wrote past its rectangle";
                for (int y = 0; y < height; ++y) {
                    for (int x = 0; x < width; ++x) {
                        const size_t i = size_t(y) * width + size_t(x);
                        const Ray ray = NCL::CSC8503::CollisionDetection::BuildRayFromMouse(
                            camera, NCL::Maths::Vector2(float(x0 + x) + 0.5f, float(y0 + y) + 0.5f), screen);
                        RayCollision want;
                        const bool found = w.world.RaycastClosest(ray, want, settings);
                        ASSERT_EQ(hit[i], found ? 1 : 0) << name << " variant " << variant << " pixel " << x << "," << y;
                        if (found) {
                            ASSERT_TRUE(IdenticalBits(out[i], want)) << name << " variant " << variant << " pixel " << x << "," << y;
                        }
                        ++compared;
                        hits += found;
                    }
                }
            }
        }
        EXPECT_GT(hits, compared / 10) << "the camera must see the world";
        RecordProperty("compared", compared);
        RecordProperty("hits", hits);
    }

    // Rectangles smaller than a tile or a quad, and thin ones: every pixel answered once, in row
    // order, nothing written past the rectangle.
    TEST(RayTileQuery, SmallAndThinRectanglesAnswerEveryPixel) {
        TileWorld w(7305u, 300);
        const NCL::CSC8503::Camera camera(-10.0f, 20.0f, Vector3(12.0f, 15.0f, 45.0f));
        const NCL::Maths::Vector2 screen(640.0f, 360.0f);
        const RaycastSettings settings;
        const int sizes[][2] = {{1, 1}, {3, 1}, {1, 5}, {4, 4}, {5, 3}, {8, 8}, {9, 8}, {8, 9}, {17, 2}, {2, 17}, {70, 1}};
        for (const auto& size : sizes) {
            const int width = size[0], height = size[1];
            std::vector<RayCollision> out(size_t(width * height) + 1);
            std::vector<uint8_t> hit(size_t(width * height) + 1, 2);
            w.world.RaycastPixels(camera, screen, 300, 150, width, height, out, hit, settings, 1);
            ASSERT_EQ(hit[size_t(width * height)], 2) << width << "x" << height << ": written past the rectangle";
            for (int y = 0; y < height; ++y) {
                for (int x = 0; x < width; ++x) {
                    const size_t i = size_t(y) * size_t(width) + size_t(x);
                    const Ray ray = NCL::CSC8503::CollisionDetection::BuildRayFromMouse(
                        camera, NCL::Maths::Vector2(float(300 + x) + 0.5f, float(150 + y) + 0.5f), screen);
                    RayCollision want;
                    const bool found = w.world.RaycastClosest(ray, want, settings);
                    ASSERT_EQ(hit[i], found ? 1 : 0) << width << "x" << height << " pixel " << x << "," << y;
                    if (found) {
                        ASSERT_TRUE(IdenticalBits(out[i], want)) << width << "x" << height << " pixel " << x << "," << y;
                    }
                }
            }
        }
    }

    // The same window's 8x8 tiles, each given to the structure directly: nearly all must be walked
    // as one tile (else the test above checked the fallback only), and a run of incoherent rays
    // must not be.
    TEST(RayTileQuery, CoherentTilesAreWalkedAsOneAndIncoherentRunsAreNot) {
        const RestorePath restore;
        TileWorld w(7303u, 800);
        w.world.UpdateAccelerationStructure();
        const NCL::CSC8503::WorldBVH& accel = TileWorld::Open::Structure(w.world);
        const NCL::CSC8503::Camera camera(-10.0f, 20.0f, Vector3(12.0f, 15.0f, 45.0f));
        const NCL::Maths::Vector2 screen(640.0f, 360.0f);
        const RaycastSettings settings;
        int tiles = 0, walked = 0;
        std::vector<Ray> rays;
        RayCollision out[64];
        uint8_t hit[64];
        for (int ty = 0; ty < 360; ty += 40) {
            for (int tx = 0; tx < 640; tx += 40) {
                rays.clear();
                for (int k = 0; k < 64; ++k) {
                    rays.push_back(NCL::CSC8503::CollisionDetection::BuildRayFromMouse(
                        camera, NCL::Maths::Vector2(float(tx + k % 8) + 0.5f, float(ty + k / 8) + 0.5f), screen));
                }
                ++tiles;
                walked += accel.ClosestTile(rays, settings, false, out, hit) ? 1 : 0;
                for (int k = 0; k < 64; ++k) {
                    RayCollision want;
                    const bool found = w.world.RaycastClosest(rays[size_t(k)], want, settings);
                    ASSERT_EQ(hit[k], found ? 1 : 0) << "tile " << tx << "," << ty << " ray " << k;
                    if (found) {
                        ASSERT_TRUE(IdenticalBits(out[k], want)) << "tile " << tx << "," << ty << " ray " << k;
                    }
                }
            }
        }
        // Tiles straddling a change of direction sign (the screen's centre column and row) fall back.
        EXPECT_GE(walked, tiles * 3 / 4) << walked << " of " << tiles << " tiles walked as one";
        std::mt19937 rng(7304u);
        rays.clear();
        for (int k = 0; k < 64; ++k) {
            rays.push_back(Ray(RandomPoint(rng, 30.0f), RandomUnitVector(rng)));
        }
        EXPECT_FALSE(accel.ClosestTile(rays, settings, false, out, hit));
    }
}
