#include "render/progressive_schedule.h"

#include <algorithm>
#include <cmath>

namespace meshsmooth::render {

void ProgressiveSchedule::restart(std::vector<PrimitiveRuns> parts, size_t chunk) {
  parts_ = std::move(parts);
  chunk_ = std::max<size_t>(1, chunk);
  part_ = run_ = 0;
  offset_ = 0;
  handed_out_ = total_chunks_ = 0;
  for (const PrimitiveRuns& p : parts_)
    for (const auto& r : p) total_chunks_ += (size_t(r[1]) + chunk_ - 1) / chunk_;
  cancelled_ = false;
  started_ = true;
  skip_empty();
}

// Moves past empty runs and finished parts to the next chunk to hand out.
void ProgressiveSchedule::skip_empty() {
  while (part_ < parts_.size()) {
    const PrimitiveRuns& p = parts_[part_];
    if (run_ < p.size() && offset_ < p[run_][1]) return;
    if (run_ < p.size()) {
      ++run_;
    } else {
      ++part_;
      run_ = 0;
    }
    offset_ = 0;
  }
}

std::vector<DrawPiece> ProgressiveSchedule::next(size_t max_chunks) {
  std::vector<DrawPiece> pieces;
  size_t left = std::max<size_t>(1, max_chunks);
  while (left > 0 && !done()) {
    const auto& r = parts_[part_][run_];
    const size_t remaining = r[1] - offset_;
    const size_t chunks_in_run = (remaining + chunk_ - 1) / chunk_;
    const size_t take = std::min(left, chunks_in_run);
    const uint32_t count = uint32_t(std::min(remaining, take * chunk_));
    pieces.push_back({part_, r[0] + offset_, count});
    offset_ += count;
    left -= take;
    handed_out_ += take;
    skip_empty();
  }
  return pieces;
}

void ProgressiveSchedule::cancel() {
  part_ = parts_.size();
  cancelled_ = true;
}

size_t FrameBudget::chunks(double spent_ms) const {
  if (ms_per_chunk_ <= 0 || spent_ms <= 0) return chunks_;
  const double left = std::max(0.0, options_.target_ms - spent_ms);
  return std::min(chunks_, std::max<size_t>(1, size_t(std::floor(left / ms_per_chunk_))));
}

void FrameBudget::record(size_t chunks, double ms) {
  if (chunks == 0) return;
  const double measured = std::max(ms, 0.0) / double(chunks);
  if (ms_per_chunk_ < 0 || measured > ms_per_chunk_)
    ms_per_chunk_ = measured;
  else
    ms_per_chunk_ = 0.5 * (ms_per_chunk_ + measured);
  const double fit = ms_per_chunk_ > 0 ? options_.target_ms / ms_per_chunk_ : 1e18;
  const double grown = std::max(1.0, double(chunks_) * options_.max_growth);
  chunks_ = size_t(std::max(1.0, std::floor(std::min(fit, grown))));
}

}  // namespace meshsmooth::render
