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

class WaitSet {
 public:
  explicit WaitSet(const Participant& participant);

  /// Wake-up source any thread may trigger; `wait` reports it as kGuard.
  void trigger() const;
  /// Attaches a read condition (any sample state) on `reader`; `wait` reports `token` when it has
  /// data.
  void attach_reader(dds_entity_t reader, dds_attach_t token);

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
