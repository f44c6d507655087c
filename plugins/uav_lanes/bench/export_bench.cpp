// Where the time of `agrimap-cli run` outside the steps goes on a large cloud: reading it,
// hashing the input (provenance), and writing the cloud in each format of io::export_formats,
// one at a time. Prints Markdown table rows [s] and the sizes.
//   uav_export_bench FILE.las|.ply|.pcd OUT_DIR [REPEATS=1]
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "io/dataset.h"
#include "io/export.h"
#include "model/cloud.h"
#include "pipeline/hash.h"

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace agrimap;
  if (argc < 3) {
    std::fprintf(stderr, "usage: uav_export_bench FILE OUT_DIR [REPEATS=1]\n");
    return 2;
  }
  const std::string path = argv[1], out = argv[2];
  const int repeats = argc > 3 ? std::max(1, std::atoi(argv[3])) : 1;
  std::filesystem::create_directories(out);
  auto t0 = std::chrono::steady_clock::now();
  auto dataset = io::open_dataset(path);
  if (!dataset.ok()) return std::fprintf(stderr, "%s\n", dataset.error().c_str()), 1;
  pipeline::Context ctx;
  auto product = (*dataset)->read((*dataset)->streams().at(0).name, 0, ctx);
  if (!product.ok()) return std::fprintf(stderr, "%s\n", product.error().c_str()), 1;
  const double read_s = seconds_since(t0);
  const auto* frame = product->get<PointCloudFrame>();
  if (!frame) return std::fprintf(stderr, "%s: not a cloud\n", path.c_str()), 1;
  std::printf("| read | %s | %.2f M points | %.2f |\n", path.c_str(), frame->cloud->size() / 1e6,
              read_s);
  t0 = std::chrono::steady_clock::now();
  auto hash = pipeline::file_hash_text(path);
  std::printf("| input hash | %s | | %.2f |\n", hash.ok() ? hash->c_str() : "-", seconds_since(t0));
  for (const auto& format : io::export_formats(*product)) {
    for (int r = 0; r < repeats; ++r) {
      t0 = std::chrono::steady_clock::now();
      auto files = io::export_product_files(*product, "cloud", out, {}, {format.name});
      const double s = seconds_since(t0);
      if (!files.ok()) return std::fprintf(stderr, "%s\n", files.error().c_str()), 1;
      const auto bytes = std::filesystem::file_size(files->front());
      std::printf("| write %s | %.1f MB | %.0f MB/s | %.2f |\n", format.name.c_str(), bytes / 1e6,
                  bytes / 1e6 / s, s);
    }
  }
  return 0;
}
