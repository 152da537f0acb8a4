#include "ethoarena/console/claims.hpp"

namespace ethoarena::console {

std::optional<Claims::Holder> Claims::take(Person person, std::uint64_t client,
                                           const std::string& name) {
  auto& h = holders_[static_cast<std::size_t>(person)];
  if (h && h->client != client) return h;
  h = Holder{client, name};
  return std::nullopt;
}

bool Claims::release(Person person, std::uint64_t client) {
  auto& h = holders_[static_cast<std::size_t>(person)];
  if (!h || h->client != client) return false;
  h.reset();
  return true;
}

std::vector<Person> Claims::release_all(std::uint64_t client) {
  std::vector<Person> out;
  for (const auto p : {Person::kOwner, Person::kStranger}) {
    if (release(p, client)) out.push_back(p);
  }
  return out;
}

}  // namespace ethoarena::console
