// Under mpirun only rank 0 writes a command's outputs. The other ranks compute the same results
// (they take part in every exchange of replications, src/distributed/ranks.hpp) and write them into
// a scratch directory of their own that is removed when the command ends.
#pragma once

#include <filesystem>
#include <system_error>
#include <unistd.h>

#include <fmt/format.h>

#include "distributed/ranks.hpp"

namespace pedroute::cli {

class RankOutput {
 public:
  explicit RankOutput(std::filesystem::path out) : out_(std::move(out)) {
    const Ranks ranks = world_ranks();
    if (ranks.root()) return;
    out_ = std::filesystem::temp_directory_path() / fmt::format("pedroute-rank{}-{}", ranks.rank, ::getpid());
    scratch_ = true;
  }
  ~RankOutput() {
    std::error_code ignored;
    if (scratch_) std::filesystem::remove_all(out_, ignored);
  }
  RankOutput(const RankOutput&) = delete;
  RankOutput& operator=(const RankOutput&) = delete;
  const std::filesystem::path& path() const { return out_; }

 private:
  std::filesystem::path out_;
  bool scratch_ = false;
};

}  // namespace pedroute::cli
