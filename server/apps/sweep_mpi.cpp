#include "sweep_mpi.hpp"

#include "marops/core/error.hpp"

#ifdef MAROPS_HAVE_MPI
#include <mpi.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include "cli_common.hpp"
#include "sweep_design.hpp"
#include "sweep_file.hpp"
#include "sweep_results.hpp"
#include "sweep_run.hpp"
#endif

namespace marops::app {

#ifndef MAROPS_HAVE_MPI

bool mpi_available() { return false; }

int run_sweep_mpi(const std::string&, const std::string&, bool, bool, ResultFormat) {
  throw_usage("--mpi: this marops was built without MPI (install an MPI, e.g. Debian's libopenmpi-dev, and rebuild "
              "with -DMAROPS_WITH_MPI=ON); --shard K/N runs a sweep in parts without it");
}

#else

namespace fs = std::filesystem;

namespace {

// Tags: a worker's request for work (carrying the result of its last case, or nothing), rank 0's answer.
constexpr int tag_result = 1, tag_case = 2, tag_stop = 3;

// Initializes MPI (threads: only the main thread of a rank calls MPI) and finalizes it on every path out.
struct MpiSession {
  MpiSession() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
  }
  ~MpiSession() { MPI_Finalize(); }
  int rank = 0, size = 1;
};

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A worker's kept files: written into a private temporary folder, read into the result, the folder removed.
void collect_files(CaseResult& r, const fs::path& dir) {
  if (!fs::exists(dir)) return;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) r.files.emplace_back(fs::relative(e.path(), dir).generic_string(), read_bytes(e.path()));
  }
  fs::remove_all(dir);
}

void write_files(const CaseResult& r, const fs::path& dir) {
  for (const auto& [path, bytes] : r.files) {
    fs::create_directories((dir / path).parent_path());
    std::ofstream out(dir / path, std::ios::binary);
    if (!out) throw Error(ErrorCategory::io, "cannot write '" + (dir / path).string() + "'");
    out << bytes;
  }
}

void send_text(const std::string& text, int to, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

void worker(const Sweep& sweep, const SweepDesign& design, const SweepLayout& layout, bool keep_runs, int rank) {
  const fs::path scratch = fs::temp_directory_path() / ("marops_sweep_rank" + std::to_string(rank) + "_" + std::to_string(::getpid()));
  std::string reply;  // empty: the first request
  for (;;) {
    send_text(reply, 0, tag_result);
    unsigned long long c = 0;
    MPI_Status status;
    MPI_Recv(&c, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == tag_stop) return;
    const fs::path keep = scratch / ("case_" + std::to_string(c));
    CaseResult r = run_case(sweep, design, layout, c, keep_runs ? keep.string() : "");
    if (keep_runs) collect_files(r, keep);
    reply = case_to_json(c, r).dump();
  }
}

}  // namespace

bool mpi_available() { return true; }

int run_sweep_mpi(const std::string& path, const std::string& out_dir, bool quiet, bool keep_runs, ResultFormat format) {
  MpiSession mpi;
  const bool root = mpi.rank == 0;
  // Every rank reads the sweep and checks the first case: deterministic, so all of them agree; only rank 0 reports.
  Sweep sweep;
  SweepDesign design;
  SweepLayout layout;
  try {
    sweep = read_sweep(path);
    design = design_sweep(sweep);
    if (root) fs::create_directories(out_dir);
    layout = check_sweep(sweep, design);
  } catch (const Error&) {
    if (root) throw;
    return 0;
  }
  if (!root) {
    worker(sweep, design, layout, keep_runs, mpi.rank);
    return 0;
  }
  const std::size_t n = design.cases.size();
  std::vector<CaseResult> results(n);
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex results_mutex;
  ProgressBar bar(!quiet && stderr_is_terminal());
  const auto finished = [&](std::size_t c, CaseResult r) {
    std::lock_guard<std::mutex> lock(results_mutex);
    results[c] = std::move(r);
    bar.update(double(++done) / double(n));
  };
  // Rank 0's own share: a thread that takes cases from the same counter as the workers' requests.
  std::thread local([&] {
    for (std::size_t c = next++; c < n; c = next++) {
      finished(c, run_case(sweep, design, layout, c, keep_runs ? (fs::path(out_dir) / kept_run_folder(c)).string() : ""));
    }
  });
  int stopped = 0;
  while (stopped < mpi.size - 1) {
    int ready = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, tag_result, MPI_COMM_WORLD, &ready, &status);
    if (!ready) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));  // polls without spinning a core the cases need
      continue;
    }
    int bytes = 0;
    MPI_Get_count(&status, MPI_CHAR, &bytes);
    std::string text(static_cast<std::size_t>(bytes), '\0');
    MPI_Recv(text.data(), bytes, MPI_CHAR, status.MPI_SOURCE, tag_result, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (!text.empty()) {
      auto [c, r] = case_from_json(nlohmann::json::parse(text));
      if (keep_runs) write_files(r, fs::path(out_dir) / kept_run_folder(c));
      r.files.clear();
      finished(c, std::move(r));
    }
    unsigned long long c = next++;
    if (c < n) {
      MPI_Send(&c, 1, MPI_UNSIGNED_LONG_LONG, status.MPI_SOURCE, tag_case, MPI_COMM_WORLD);
    } else {
      MPI_Send(&c, 1, MPI_UNSIGNED_LONG_LONG, status.MPI_SOURCE, tag_stop, MPI_COMM_WORLD);
      ++stopped;
    }
  }
  local.join();
  bar.finish();
  return write_sweep_outputs(sweep, design, layout, results, out_dir, quiet, format) == 0 ? 0 : 1;
}

#endif

}  // namespace marops::app
