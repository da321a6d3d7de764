#include "BenchOptions.h"

#include "BenchScene.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace {
    using RaycastBench::EmbreeQuality;

    void PrintHelp() {
        std::puts(
            "raycast-bench [options]\n"
            "  --sizes LIST        object counts, comma separated (100,1k,10k,100k,1M; default all five)\n"
            "  --rays N            incoherent rays (default 200k)\n"
            "  --camera WxH        coherent primary rays, one per pixel (default 1280x720)\n"
            "  --repeats R         timed passes per engine, interleaved (pass r of every engine before pass\n"
            "                      r + 1 of any); the median, fastest and median CPU time reported (default 3)\n"
            "  --budget S          longest timed pass of one engine before its ray count is cut (default 30 s)\n"
            "  --embree-quality Q  medium (default) or high\n"
            "  --embree-packets P  tiles (default: 4x2 or 4x4 pixels) or rows (8 or 16 consecutive pixels of\n"
            "                      a row): the camera ray packets of the Embree user-geometry rows, and the\n"
            "                      order ours batch rows get the camera rays in (8x8 tiles of 4x4 quads, or rows)\n"
            "  --batch-interleave M  how ours batch rows walk incoherent rays: auto (default: interleaved\n"
            "                      when the structure passes 32 MiB), always or never\n"
            "  --no-bullet-optimize  leave Bullet's dbvt as built by insertion (default: optimize())\n"
            "  --bullet-gjk        Bullet's GJK ray/convex cast instead of its default sub-simplex one\n"
            "  --counts            after the timed passes, count per ray the nodes, leaf blocks and shape tests of\n"
            "                      ours (RaycastClosest) and Embree's user geometry (its intersect callbacks), on\n"
            "                      the same rays; the timed loops count nothing\n"
            "  --seed N            scene and ray seed\n"
            "  --mismatches K      print the first K disagreeing rays of each pair (to stderr)\n"
            "  --skip LIST         leave engines out: exhaustive, batch, bullet, embree (triangles),\n"
            "                      embree-user (user geometry, every row), mesh (the triangle-mesh scenes),\n"
            "                      paths (ours with the avx2 and baseline query paths forced) (comma separated)\n"
            "  --mesh-triangles N  triangles of the generated mesh scene (default 262k; the torus scene is\n"
            "                      Assets/Meshes/torus.obj)\n"
            "  --quick             smoke run: 1k objects, 2k rays, 160x90 camera, one pass, an 8k-triangle generated\n"
            "                      mesh; exit status 1\n"
            "                      when ours differs from the exhaustive loop or Embree's user geometry at all\n"
            "                      (object or distance bits), from Embree's triangles other than\n"
            "                      by near ties, grazing and edge rays, or from Bullet on more than 0.5%\n"
            "                      of the rays without such a reason; or, on the mesh scenes, when ours\n"
            "                      differs from the exhaustive triangle loop at all, or from Embree's\n"
            "                      triangles other than at a triangle edge");
    }
}

std::optional<RaycastBench::Options> RaycastBench::ParseOptions(int argc, char** argv) {
        Options o;
        for (int i = 0; i < argc; ++i) {
            if (i) {
                o.commandLine.push_back(' ');
            }
            o.commandLine.append(argv[i]);
        }
        auto value = [&](int& i) -> std::string { return i + 1 < argc ? argv[++i] : ""; };
        for (int i = 1; i < argc; ++i) {
            const std::string a = argv[i];
            if (a == "--help" || a == "-h") {
                PrintHelp();
                return std::nullopt;
            } else if (a == "--quick") {
                o.quick = true;
            } else if (a == "--counts") {
                o.counts = true;
            } else if (a == "--sizes") {
                o.sizes.clear();
                std::stringstream list(value(i));
                for (std::string item; std::getline(list, item, ',');) {
                    const std::size_t n = ParseCount(item);
                    if (n == 0) {
                        std::fprintf(stderr, "raycast-bench: --sizes: cannot read '%s'\n", item.c_str());
                        return std::nullopt;
                    }
                    o.sizes.push_back(n);
                }
            } else if (a == "--rays") {
                o.incoherentRays = ParseCount(value(i));
            } else if (a == "--camera") {
                const std::string v = value(i);
                if (std::sscanf(v.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width <= 0 || o.height <= 0) {
                    std::fprintf(stderr, "raycast-bench: --camera: expected WxH, got '%s'\n", v.c_str());
                    return std::nullopt;
                }
            } else if (a == "--repeats") {
                o.repeats = std::max(1, std::atoi(value(i).c_str()));
            } else if (a == "--budget") {
                o.budgetSeconds = std::max(0.1, std::atof(value(i).c_str()));
            } else if (a == "--embree-quality") {
                const std::string v = value(i);
                if (v != "medium" && v != "high") {
                    std::fprintf(stderr, "raycast-bench: --embree-quality: medium or high, got '%s'\n", v.c_str());
                    return std::nullopt;
                }
                o.embreeQuality = v == "high" ? EmbreeQuality::High : EmbreeQuality::Medium;
            } else if (a == "--embree-packets") {
                const std::string v = value(i);
                if (v != "rows" && v != "tiles") {
                    std::fprintf(stderr, "raycast-bench: --embree-packets: rows or tiles, got '%s'\n", v.c_str());
                    return std::nullopt;
                }
                o.embreeTiles = v == "tiles";
            } else if (a == "--batch-interleave") {
                o.batchInterleave = value(i);
                if (o.batchInterleave != "auto" && o.batchInterleave != "always" && o.batchInterleave != "never") {
                    std::fprintf(stderr, "raycast-bench: --batch-interleave: auto, always or never, got '%s'\n",
                                 o.batchInterleave.c_str());
                    return std::nullopt;
                }
            } else if (a == "--no-bullet-optimize") {
                o.bulletOptimise = false;
            } else if (a == "--bullet-gjk") {
                o.bulletGjk = true;
            } else if (a == "--skip") {
                std::stringstream list(value(i));
                for (std::string item; std::getline(list, item, ',');) {
                    bool* flag = item == "exhaustive" ? &o.skipExhaustive : item == "batch" ? &o.skipBatch
                               : item == "bullet" ? &o.skipBullet : item == "embree" ? &o.skipEmbree
                               : item == "embree-user" ? &o.skipEmbreeUser : item == "mesh" ? &o.skipMesh
                               : item == "paths" ? &o.skipPaths : nullptr;
                    if (!flag) {
                        std::fprintf(stderr, "raycast-bench: --skip: unknown engine '%s'\n", item.c_str());
                        return std::nullopt;
                    }
                    *flag = true;
                }
            } else if (a == "--mesh-triangles") {
                o.meshTriangles = ParseCount(value(i));
                if (o.meshTriangles < 16) {
                    std::fprintf(stderr, "raycast-bench: --mesh-triangles: at least 16\n");
                    return std::nullopt;
                }
            } else if (a == "--mismatches") {
                o.showMismatches = std::max(0, std::atoi(value(i).c_str()));
            } else if (a == "--seed") {
                o.seed = std::strtoull(value(i).c_str(), nullptr, 0);
            } else {
                std::fprintf(stderr, "raycast-bench: unknown option '%s' (try --help)\n", a.c_str());
                return std::nullopt;
            }
        }
        if (o.quick) {
            o.sizes = {1000};
            o.incoherentRays = 2000;
            o.width = 160;
            o.height = 90;
            o.repeats = 1;
            o.meshTriangles = 8192;
        }
        if (o.incoherentRays == 0) {
            std::fprintf(stderr, "raycast-bench: --rays must be positive\n");
            return std::nullopt;
        }
        return o;
    }
