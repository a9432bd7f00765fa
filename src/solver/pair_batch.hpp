#pragma once
// One thread's batch of particle-particle contacts between the pair loop's passes: the pairs in
// reach are gathered here (ContactBatchField layout, src/contact/contact_batch.hpp), the law runs
// over all of them at once, and their results are then filed in list order. Reused from batch
// to batch and step to step, so that the pair loop allocates nothing once it has grown.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "contact/contact_batch.hpp"
#include "contact/pair_params.hpp"

namespace clod {

// One per thread, each on its own cache lines: the threads change their size at every lane.
class alignas(64) PairBatch {
 public:
  /// Lanes after which the pair loop runs the law (at the end of a row): a batch's fields then
  /// stay within the core's first-level cache.
  static constexpr std::size_t kFlushLanes = 64;

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return capacity_; }
  const PairParams* params() const { return params_; }

  /// Room for `more` lanes beyond the current ones, keeping them.
  void reserve_more(std::size_t more) {
    const std::size_t needed = size_ + more;
    if (needed <= capacity_) return;
    const std::size_t capacity = std::max({needed, 2 * capacity_, 2 * kFlushLanes});
    std::vector<double> data(kBatchFieldCount * capacity);
    for (std::size_t f = 0; f < kBatchFieldCount; ++f)
      std::copy_n(data_.begin() + static_cast<std::ptrdiff_t>(f * capacity_), size_,
                  data.begin() + static_cast<std::ptrdiff_t>(f * capacity));
    data_.swap(data);
    state_.resize(capacity);
    pair_.resize(capacity);
    row_.resize(capacity);
    partner_.resize(capacity);
    capacity_ = capacity;
  }

  /// Appends a lane for pair k = (i, j) with parameters `params` (all lanes share them) and
  /// returns its index; the caller fills its input fields with set().
  std::size_t add(const PairParams& params, std::size_t pair, std::uint32_t row,
                  std::uint32_t partner) {
    params_ = &params;
    pair_[size_] = pair;
    row_[size_] = row;
    partner_[size_] = partner;
    return size_++;
  }
  /// The fields' storage, field f of lane l at f * capacity() + l: valid until reserve_more()
  /// grows it. The pair loop writes through it, so that the compiler need not reload the
  /// batch's own members after every store.
  double* fields() { return data_.data(); }
  void set(ContactBatchField field, std::size_t lane, double value) {
    data_[field * capacity_ + lane] = value;
  }
  double get(ContactBatchField field, std::size_t lane) const {
    return data_[field * capacity_ + lane];
  }
  std::size_t pair(std::size_t lane) const { return pair_[lane]; }
  std::uint32_t row(std::size_t lane) const { return row_[lane]; }
  std::uint32_t partner(std::size_t lane) const { return partner_[lane]; }
  BatchLaneState state(std::size_t lane) const { return static_cast<BatchLaneState>(state_[lane]); }

  /// Runs the batched law over the lanes, or marks them all for the scalar law when it does not
  /// cover their parameters or `batched` is false.
  void evaluate(double dt, bool batched) {
    if (batched && batch_law_covers(*params_)) {
      evaluate_contact_batch(*params_, data_.data(), state_.data(), capacity_, size_, dt);
    } else {
      std::fill_n(state_.begin(), size_, std::uint8_t{kBatchScalar});
    }
  }
  void clear() { size_ = 0; }

 private:
  std::vector<double> data_;  // field after field, capacity_ each
  std::vector<std::uint8_t> state_;
  std::vector<std::size_t> pair_;
  std::vector<std::uint32_t> row_, partner_;
  std::size_t size_ = 0, capacity_ = 0;
  const PairParams* params_ = nullptr;
};

}  // namespace clod
