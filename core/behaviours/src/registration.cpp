#include "ethoarena/behaviours/registration.hpp"

#include <algorithm>
#include <cmath>

#include "ethoarena/behaviours/tasks.hpp"
#include "ethoarena/five/colon.hpp"
#include "ethoarena/friq/registry.hpp"

namespace ethoarena::behaviours {

namespace {

using friq::Dimension;

// Insertion epsilons above half of every grid gap: new rules always sit on the grid (as for
// cart-pole), so the learned rules carry the grid's linguistic names.
Dimension distance_dimension(std::string name, std::string description) {
  return {std::move(name),
          std::move(description),
          distance_grid(),
          3.0,
          1.0,
          five::colon(0.0, 0.05, 8.0),
          {"Zero", "Contact", "Close", "Near", "Mid", "Far"}};
}

Dimension flag_dimension(std::string name, std::string description) {
  return {
      std::move(name), std::move(description), {0.0, 1.0}, 0.6, 6.0, five::colon(0.0, 0.01, 1.0),
      {"No", "Yes"}};
}

Dimension level_dimension(std::string name, std::string description) {
  return {std::move(name),
          std::move(description),
          component_levels(),
          0.3,
          2.0,
          five::colon(0.0, 0.01, 1.0),
          {"Zero", "Half", "Full"}};
}

// Distances to 0.1 m and levels to 0.05, clamped to the universes: the Q model's weight cache
// then sees a few thousand distinct states instead of every float.
friq::Quantiser sst_quantiser(std::vector<Dimension> dims) {
  return [dims = std::move(dims)](const friq::Observation& raw) {
    friq::Observation out(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
      const auto& u = i < dims.size() ? dims[i].universe : std::vector<double>{0.0, 1.0};
      const double step = u.back() > 1.0 ? 0.1 : 0.05;
      const double v = std::isnan(raw[i]) ? u.front() : std::round(raw[i] / step) * step;
      out[i] = std::clamp(v, u.front(), u.back());
    }
    return out;
  };
}

friq::LearningParameters sst_parameters(std::size_t episodes, double alpha) {
  friq::LearningParameters p;
  p.alpha = alpha;
  p.gamma = 0.9;
  p.epsilon = 0.0;
  p.qdiff_pos_boundary = 0.2;
  p.qdiff_neg_boundary = -0.2;
  p.qdiff_final_tolerance = 0.05;
  p.max_episodes = episodes;
  // Tuned with the gradient update and the newest rule updated too (docs/friq.md, "Learned
  // behaviour components"): plain `friq train sst-…` runs with these.
  p.gradient_update = true;
  p.exclude_newest_rule = false;
  return p;
}

template <class Task>
std::unique_ptr<friq::Environment> make() {
  return std::make_unique<Task>();
}

}  // namespace

const std::vector<double>& distance_grid() {
  static const std::vector<double> grid{0.0, 0.6, 1.2, 2.4, 4.8, 8.0};
  return grid;
}

friq::Problem approach_owner_preset() {
  friq::Problem p;
  p.states = {flag_dimension("DogWantsOwner", "the motivation to go to the owner"),
              distance_dimension("OwnerToDogDistance", "dog-owner distance [m]"),
              distance_dimension("StrangerToDogDistance", "dog-stranger distance [m]")};
  p.action = level_dimension("DogGoesToOwner", "level of the go-to-owner component");
  p.quantise = sst_quantiser(p.states);
  p.parameters = sst_parameters(300, 0.2);
  return p;
}

friq::Problem fetch_toy_preset() {
  friq::Problem p;
  p.states = {flag_dimension("DogHoldsToy", "the dog has the toy in its mouth"),
              distance_dimension("DogToToyDistance", "dog-toy distance [m] (0 while held)"),
              distance_dimension("OwnerToDogDistance", "dog-partner distance [m]")};
  p.action = level_dimension("DogGoesToToy", "level of the go-to-toy component");
  p.quantise = sst_quantiser(p.states);
  p.parameters = sst_parameters(300, 0.1);
  return p;
}

friq::Problem wait_at_door_preset() {
  friq::Problem p;
  p.states = {flag_dimension("OwnerInTheRoom", "the owner is in the room"),
              {"OwnerJustEntered",
               "1 at the owner's entry, fading to 0 over 30 s",
               {0.0, 0.5, 1.0},
               0.3,
               2.0,
               five::colon(0.0, 0.01, 1.0),
               {"Long", "Recent", "Just"}},
              distance_dimension("DogToDoorDistance", "dog-door distance [m]")};
  p.action = {"DogGoesToDoor",
              "level of the go-to-door component",
              {0.0, 1.0},
              0.6,
              1.0,
              five::colon(0.0, 0.01, 1.0),
              {"Zero", "Full"}};
  p.quantise = sst_quantiser(p.states);
  p.parameters = sst_parameters(300, 0.1);
  return p;
}

void register_sst_environments() {
  friq::register_env({"sst-approach-owner",
                      "SST: reach and keep contact with the owner when wanted, no collision",
                      make<ApproachOwner>, ApproachOwner::kMaxSteps, 0.0, approach_owner_preset});
  friq::register_env({"sst-fetch-toy", "SST: pick the toy up and bring it to the walking partner",
                      make<FetchToy>, FetchToy::kMaxSteps, 0.0, fetch_toy_preset});
  friq::register_env({"sst-wait-at-door",
                      "SST: wait at the door while the owner is out, greet them when back",
                      make<WaitAtDoor>, WaitAtDoor::kMaxSteps, 0.0, wait_at_door_preset});
}

}  // namespace ethoarena::behaviours
