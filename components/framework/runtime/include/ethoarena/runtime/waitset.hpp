#pragma once
/// @file
/// A DDS waitset with a guard condition that any thread (or a signal watcher) can trigger, plus
/// read conditions for readers. Used by the component main loop; usable on its own.

#include <dds/dds.h>

#include <chrono>
#include <vector>

#include "ethoarena/runtime/entity.hpp"
#include "ethoarena/runtime/participant.hpp"

namespace ethoarena::runtime {

/// Waits for data on one reader. Owns its waitset and read condition for as long as the reader
/// lives, so a wait costs one dds_waitset_wait, not the creation and deletion of two entities (a
/// lock-step loop waits several times per tick). Several threads may wait at once.
class DataWaiter {
 public:
  DataWaiter() = default;
  /// Any-state read condition on `reader`, on a waitset of the reader's participant.
  explicit DataWaiter(dds_entity_t reader);
  /// Also wakes when `reader` (of the same participant) has samples: one wait for several
  /// readers, e.g. the lock-step master waiting for acks and for answers it counts as acks.
  void add(dds_entity_t reader);
  /// True when a reader has samples (read or not), false when `timeout` passed first.
  [[nodiscard]] bool wait(std::chrono::nanoseconds timeout) const;

 private:
  Entity waitset_;
  Entity condition_;
  std::vector<Entity> more_;  ///< the read conditions of add()
};

class WaitSet {
 public:
  explicit WaitSet(const Participant& participant);

  /// Wake-up source any thread may trigger; `wait` reports it as kGuard.
  void trigger() const;
  /// Attaches a read condition on `reader`; `wait` reports `token` while it holds samples in one of
  /// the `mask` states (default: any, i.e. until they are taken; DDS_NOT_READ_SAMPLE_STATE: until
  /// they are read or taken).
  void attach_reader(dds_entity_t reader, dds_attach_t token, uint32_t mask = DDS_ANY_STATE);

  static constexpr dds_attach_t kGuard = -1;
  /// Waits until something triggers or `timeout` passes; returns the tokens that triggered (the
  /// guard is reset before returning).
  [[nodiscard]] std::vector<dds_attach_t> wait(std::chrono::nanoseconds timeout);

 private:
  Entity waitset_;
  Entity guard_;
  std::vector<Entity> conditions_;
};

}  // namespace ethoarena::runtime
