#pragma once
/// @file
/// The console's home-care scene (docs/console.md, "Scenes"; docs/homecare.md, "Console"): the
/// apartment of the run's scene file (rooms, doorways, furniture, forbidden zones with whether
/// they are forbidden now), the resident (the true neck tag and posture, ResidentStep), the
/// ultrasonic fix, the robot with its alert device, the current alert and the log of its changes,
/// the caregiver's acknowledgements. The `incident` command becomes the resident's
/// IncidentCommand on ethoarena/homecare/incident_command, signed with the operator's name.

#include <chrono>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/console/console_scene.hpp"
#include "ethoarena/homecare/scene_file.hpp"
#include "ethoarena/homecare_dds/topics.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/writer.hpp"

namespace ethoarena::console {

class HomecareScene final : public ConsoleScene {
 public:
  /// Acknowledgements kept for the page.
  static constexpr std::size_t kAcks = 20;
  /// `scene_file` empty: the default apartment (as `ethoarena homecare run`).
  HomecareScene(const runtime::Participant& participant, const std::filesystem::path& scene_file);
  ~HomecareScene() override;

  [[nodiscard]] std::string_view name() const noexcept override { return "homecare"; }
  [[nodiscard]] std::vector<dds_entity_t> readers() const override;
  std::vector<Event> take(bool& push) override;
  [[nodiscard]] nlohmann::json state() const override;
  [[nodiscard]] const std::deque<Event>& events() const noexcept override { return events_; }
  Event add_event(std::string kind, std::string text) override;
  std::optional<std::string> command(const std::string& who, const ClientCommand& c) override;

  /// The apartment as the page draws it (plan metres).
  [[nodiscard]] static nlohmann::json apartment_json(const homecare::Apartment& a, double t);

 private:
  struct Topics;
  Event& push_event(std::string kind, std::string text);

  homecare::Scene scene_;
  std::unique_ptr<Topics> topics_;
  double time_ = 0;
  struct Resident {
    double x = 0, y = 0, z = 0;
    std::uint8_t posture = 0;  ///< homecare::Posture
    bool walking = false;
    std::string doing;
  };
  std::optional<Resident> resident_;
  std::optional<homecare_dds::TagFix> fix_;
  std::optional<homecare_dds::RobotState> robot_;
  std::optional<homecare_dds::Alert> alert_;
  std::deque<homecare_dds::AlertAck> acks_;
  std::uint64_t incidents_sent_ = 0;
  std::deque<Event> events_;
  std::chrono::steady_clock::time_point last_push_{};
};

}  // namespace ethoarena::console
