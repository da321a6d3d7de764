#pragma once
// How raycast-bench times a pass: wall clock and the process's CPU time around one Cast call, per
// ray; the median, fastest and median CPU over the repeats.
#include "BenchMachine.h"
#include "BenchReport.h"
#include "Engines.h"

#include <algorithm>
#include <vector>

namespace RaycastBench {
    inline double Median(std::vector<double> v) {
        std::sort(v.begin(), v.end());
        const std::size_t m = v.size() / 2;
        return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
    }

    // Wall and process CPU time per ray of each timed pass of one engine on one set of rays.
    struct Passes {
        std::vector<double> wall, cpu;
        void Time(Engine& engine, const RaySubset& s, std::vector<RawHit>& out) {
            out.resize(s.rays.size());
            if (s.rays.empty()) {
                return;
            }
            const double c0 = ProcessCpuSeconds();
            const double w0 = WallSeconds();
            engine.Cast(s.rays, out);
            const double w1 = WallSeconds();
            const double c1 = ProcessCpuSeconds();
            const double n = static_cast<double>(s.rays.size());
            wall.push_back((w1 - w0) * 1e9 / n);
            cpu.push_back(std::max(0.0, c1 - c0 - CpuClockOverheadSeconds()) * 1e9 / n);
        }
        Timing Result(std::size_t rays, bool cut) const {
            Timing t;
            t.run = true;
            t.rays = rays;
            t.cut = cut;
            if (!wall.empty()) {
                t.nsPerRay = Median(wall);
                t.minNsPerRay = *std::min_element(wall.begin(), wall.end());
                t.cpuNsPerRay = Median(cpu);
            }
            return t;
        }
    };

}
