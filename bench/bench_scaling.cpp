// Engine scaling: particle-steps per second and peak memory per particle for
// N from 1e3 to 1e6, on the paper scene (bench/dense_packing.hpp: radii uniform in [0.5, 1.5] mm,
// k = 1e8 kg/s^2, gamma = 1 kg/s, gamma_b = 0.1 kg/s, dt = t_c,min / 50) under the undrained shear
// E_dot = 28.39 s^-1 diag(-1, +1, 0), dense (nu = 0.70), on one thread by default.
//
// The dense state of N = k^3 * 1000 particles is k x k x k copies of one periodic base packing of
// 1000 particles (dense_packing(10): a gas on a cubic lattice compressed isotropically to
// nu = 0.70 in 8000 steps and settled by FIRE to a loose equilibrium, as bench_engine prepares its
// N = 9261 state), i.e. a periodic packing with the base's density and contact network at every
// size, for the cost of preparing 1000 particles (compressing N = 1e6 the same way: 1.3e10
// particle-steps, half an hour). Its particles are numbered copy by copy; the engine reorders
// them into cell order at its first list build anyway. `--direct SIDE` adds a state compressed
// directly from a gas of SIDE^3 particles, to see whether the tiling changes the cost per particle;
// a --tiles entry AxBxC, an elongated box (e.g. 250x2x2: N = 1e6 with the cross-section of N =
// 4000), to separate the cost of the total size from that of the size of a slab of cells (the
// engine numbers cells x slowest).
//
// Every size runs the same strain window: --steps steps of shear (after --warmup untimed ones)
// from a fresh simulation of the state, repeated until about --particle-steps particle-steps are
// timed (one repeat at N = 1e6), so that each size does the same work per particle, the same
// neighbour-list rebuilds included. Each size runs in its own process (this program re-executed
// with --child), so that VmHWM (/proc/self/status, the peak resident memory) is that of one
// size: state, engine arrays and neighbour list, less the process's resident memory at its start.
// Sizes are interleaved over the rounds (the machine is shared and noisy); the wall-clock and the
// CPU time (CLOCK_PROCESS_CPUTIME_ID) of the timed steps are both reported.
//   OMP_NUM_THREADS=1 bench_scaling [--tiles 1,2,3,5,10,250x2x2] [--direct 20] [--rounds 2]
//                                   [--steps 400] [--particle-steps 4e8] [--warmup 20]
//                                   [--threads 1]
#include <malloc.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "dense_packing.hpp"

namespace anisogran {
namespace {

using paper_bench::dense_packing;
using paper_bench::kShearRate;
using paper_bench::paper_scene;

// The tile counts of a --tiles entry: "k" (k x k x k) or "AxBxC" (A along x, B along y, C along
// z); throws Error on anything else.
std::array<int, 3> tile_counts(const std::string& entry) {
  std::array<int, 3> k{};
  char x1 = 0, x2 = 0;
  std::istringstream in(entry);
  if (entry.find('x') == std::string::npos) {
    in >> k[0];
    k[1] = k[2] = k[0];
  } else {
    in >> k[0] >> x1 >> k[1] >> x2 >> k[2];
  }
  const bool separators = entry.find('x') == std::string::npos || (x1 == 'x' && x2 == 'x');
  if (!in || !in.eof() || !separators || k[0] < 1 || k[1] < 1 || k[2] < 1)
    throw Error("bench_scaling: tiles '" + entry + "': expected k or AxBxC, positive integers");
  return k;
}

// k[0] x k[1] x k[2] periodic copies of `base`.
PackingState tiled(const PackingState& base, const std::array<int, 3>& k) {
  PackingState state;
  state.box.lengths = base.box.lengths.cwiseProduct(Vec3(k[0], k[1], k[2]));
  Particles& p = state.particles;
  const std::size_t n = base.particles.size();
  p.resize(n * static_cast<std::size_t>(k[0] * k[1] * k[2]));
  std::size_t next = 0;
  for (int a = 0; a < k[0]; ++a)
    for (int b = 0; b < k[1]; ++b)
      for (int c = 0; c < k[2]; ++c) {
        const Vec3 shift = base.box.lengths.cwiseProduct(Vec3(a, b, c));
        for (std::size_t q = 0; q < n; ++q, ++next) {
          p.id[next] = static_cast<std::int64_t>(next);
          p.radius[next] = base.particles.radius[q];
          p.mass[next] = base.particles.mass[q];
          p.position[next] = base.particles.position[q] + shift;
          p.velocity[next] = base.particles.velocity[q];
        }
      }
  return state;
}

// A field of /proc/self/status in kB (VmHWM, VmRSS), 0 if absent.
double status_kb(const std::string& field) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind(field + ":", 0) == 0) return std::atof(line.c_str() + field.size() + 1);
  return 0;
}

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// One size: prints "N steps repeats wall_s cpu_s rate_wall rate_cpu hwm_B_per_particle
// steps_per_build pairs_per_particle nu".
int child(const std::string& tiles, int direct_side, std::int64_t steps, double particle_steps,
          std::int64_t warmup, int threads, bool fixed_mmap) {
  omp_set_num_threads(threads);
  // glibc raises its mmap threshold (up to 32 MB) each time a mapped block is freed, after which
  // freed blocks below it stay in the heap and in the resident set; fixed at its initial 128 kB,
  // every large array is mapped and unmapped, and VmHWM is the arrays' own peak.
  if (fixed_mmap) mallopt(M_MMAP_THRESHOLD, 128 * 1024);
  const double rss_start = status_kb("VmRSS");
  const PackingState state =
      direct_side > 0 ? dense_packing(direct_side) : tiled(dense_packing(10), tile_counts(tiles));
  const double n = static_cast<double>(state.particles.size());
  const std::int64_t repeats =
      std::max<std::int64_t>(1, std::llround(particle_steps / (n * static_cast<double>(steps))));
  double wall = 0, cpu = 0, pairs = 0, hwm = 0;
  std::int64_t built = 0;
  for (std::int64_t r = 0; r < repeats; ++r) {
    Simulation simulation(state, paper_scene());
    simulation.set_strain_path(StrainPath::undrained_shear(kShearRate, 1.0));
    simulation.advance(warmup);
    const std::int64_t builds = simulation.neighbor_list_builds();
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = cpu_seconds();
    simulation.advance(steps);
    cpu += cpu_seconds() - cpu_start;
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    built += simulation.neighbor_list_builds() - builds;
    pairs = static_cast<double>(simulation.neighbor_pairs());
    if (r == 0) hwm = status_kb("VmHWM") - rss_start;  // one simulation's peak
  }
  const double timed = n * static_cast<double>(steps * repeats);
  std::printf("%.0f %lld %lld %.4f %.4f %.4e %.4e %.1f %.1f %.3f %.4f\n", n,
              static_cast<long long>(steps), static_cast<long long>(repeats), wall, cpu,
              timed / wall, timed / cpu, 1024.0 * hwm / n,
              built > 0 ? static_cast<double>(steps * repeats) / static_cast<double>(built) : 0.0,
              pairs / n, volume_fraction(state.particles, state.box));
  return 0;
}

std::vector<std::string> entries(const std::string& list) {
  std::vector<std::string> values;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) values.push_back(item);
  return values;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

}  // namespace
}  // namespace anisogran

int main(int argc, char** argv) {
  using namespace anisogran;
  std::map<std::string, std::string> option{
      {"--tiles", "1,2,3,5,10"},   {"--direct", ""},     {"--rounds", "2"},  {"--steps", "400"},
      {"--particle-steps", "4e8"}, {"--warmup", "20"},   {"--threads", "1"}, {"--child", ""},
      {"--child-direct", ""},      {"--fixed-mmap", "0"}};
  for (int a = 1; a + 1 < argc; a += 2) {
    if (option.count(argv[a]) == 0) {
      std::fprintf(stderr, "bench_scaling: unknown option %s\n", argv[a]);
      return 2;
    }
    option[argv[a]] = argv[a + 1];
  }
  if (!option["--child"].empty() || !option["--child-direct"].empty()) {
    try {
      return child(option["--child"], std::atoi(option["--child-direct"].c_str()),
                   std::atoll(option["--steps"].c_str()),
                   std::atof(option["--particle-steps"].c_str()),
                   std::atoll(option["--warmup"].c_str()), std::atoi(option["--threads"].c_str()),
                   option["--fixed-mmap"] == "1");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_scaling: %s\n", e.what());
      return 1;
    }
  }

  // Runs: "t<k>" (tiled) and "d<side>" (direct), each once per round, interleaved.
  std::vector<std::string> runs;
  for (const std::string& k : entries(option["--tiles"])) runs.push_back("t" + k);
  for (const std::string& side : entries(option["--direct"])) runs.push_back("d" + side);
  const int rounds = std::atoi(option["--rounds"].c_str());
  // This executable (in popen's shell, /proc/self/exe would be the shell).
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  // One child's numbers (11 of them; fewer on failure). Options are given with their values from
  // the command line, then `extra`, whose repeats override them.
  const auto run_child = [&](const std::string& run, const std::string& extra) {
    std::string command = self + (run[0] == 't' ? " --child " : " --child-direct ") + run.substr(1);
    for (const char* name : {"--steps", "--particle-steps", "--warmup", "--threads"})
      command += std::string(" ") + name + " " + option[name];
    command += extra;
    std::vector<double> values;
    FILE* pipe = popen(command.c_str(), "r");
    if (pipe == nullptr) return values;
    char line[512] = {};
    const bool read = std::fgets(line, sizeof line, pipe) != nullptr;
    if (pclose(pipe) != 0 || !read) {
      std::fprintf(stderr, "bench_scaling: %s failed\n", command.c_str());
      return values;
    }
    std::stringstream in(line);
    for (double v; in >> v;) values.push_back(v);
    return values;
  };
  const auto print = [](const std::string& round, const std::string& run,
                        const std::vector<double>& v) {
    std::printf("%s %s %.0f %.0f %.0f %.4f %.4f %.4e %.4e %.1f %.1f %.3f %.4f\n", round.c_str(),
                run.c_str(), v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10]);
    std::fflush(stdout);
  };
  std::printf(
      "# round run N steps repeats wall_s cpu_s p-steps/s_wall p-steps/s_cpu "
      "HWM_B/particle steps/build pairs/particle nu\n");
  std::map<std::string, std::vector<std::vector<double>>> results;  // per run, per round
  for (int round = 0; round < rounds; ++round)
    for (const std::string& run : runs) {
      const std::vector<double> values = run_child(run, "");
      if (values.size() != 11) return 1;
      print(std::to_string(round), run, values);
      results[run].push_back(values);
    }
  // Memory alone: one simulation (one repeat) per size, the mmap threshold fixed (round "mem").
  std::map<std::string, double> array_memory;
  for (const std::string& run : runs) {
    const std::vector<double> values = run_child(run, " --fixed-mmap 1 --particle-steps 1");
    if (values.size() != 11) return 1;
    print("mem", run, values);
    array_memory[run] = values[7];
  }

  // Medians over the rounds; "/ first": the median over the rounds of each run's rate over that
  // of the first run of the same round. HWM: of the first simulation of each child (glibc's
  // default allocator), and with the mmap threshold fixed (the arrays' own peak).
  std::printf("\n%-5s %8s %14s %7s %14s %7s %9s %7s %11s %7s %8s\n", "run", "N", "p-steps/s wall",
              "/ first", "p-steps/s CPU", "/ first", "HWM B/p", "/ first", "fixed mmap", "/ first",
              "st/build");
  const std::vector<std::vector<double>>& first = results[runs.front()];
  std::vector<double> first_memories;
  for (const std::vector<double>& v : first) first_memories.push_back(v[7]);
  const double first_memory = median(first_memories);
  for (const std::string& run : runs) {
    std::vector<std::vector<double>> columns(6);
    for (std::size_t r = 0; r < results[run].size(); ++r) {
      const std::vector<double>& v = results[run][r];
      columns[0].push_back(v[5]);
      columns[1].push_back(v[5] / first[r][5]);
      columns[2].push_back(v[6]);
      columns[3].push_back(v[6] / first[r][6]);
      columns[4].push_back(v[7]);
      columns[5].push_back(v[8]);
    }
    std::printf("%-5s %8.0f %14.4e %7.3f %14.4e %7.3f %9.1f %7.3f %11.1f %7.3f %8.0f\n",
                run.c_str(), results[run][0][0], median(columns[0]), median(columns[1]),
                median(columns[2]), median(columns[3]), median(columns[4]),
                median(columns[4]) / first_memory, array_memory[run],
                array_memory[run] / array_memory[runs.front()], median(columns[5]));
  }
  return 0;
}
