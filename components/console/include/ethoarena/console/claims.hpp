#pragma once
/// @file
/// Who controls which person: one operator (client) at a time per person; others see the holder.
/// Not thread-safe (the console guards it with its own lock).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/console/protocol.hpp"

namespace ethoarena::console {

class Claims {
 public:
  struct Holder {
    std::uint64_t client = 0;
    std::string name;
  };
  /// Gives `person` to `client`. Returns nullopt when it now holds it (also when it already did),
  /// else the other holder, who keeps it.
  std::optional<Holder> take(Person person, std::uint64_t client, const std::string& name);
  /// Releases `person` if `client` holds it; false otherwise.
  bool release(Person person, std::uint64_t client);
  /// Releases everything `client` holds (it disconnected); returns those people.
  std::vector<Person> release_all(std::uint64_t client);
  [[nodiscard]] const std::optional<Holder>& holder(Person person) const {
    return holders_[static_cast<std::size_t>(person)];
  }
  [[nodiscard]] bool holds(Person person, std::uint64_t client) const {
    const auto& h = holder(person);
    return h && h->client == client;
  }

 private:
  std::array<std::optional<Holder>, 2> holders_;
};

}  // namespace ethoarena::console
