#include "ethoarena/ispace_io/robot_link.hpp"

#include "ethoarena/common/error.hpp"
#include "ethoarena/wire/packet.hpp"

namespace ethoarena::ispace_io {
namespace {

using wire::DecodeStatus;

class SerialLink final : public RobotLink {
 public:
  SerialLink(std::filesystem::path path, int baud, std::chrono::milliseconds retry)
      : path_(std::move(path)), baud_(baud), retry_(retry) {
    (void)baud_constant(baud_);  // a bad rate is a usage error now, not a silent retry loop
    try_connect();
  }

  bool send(const wire::RobotCommand& command) override {
    if (!port_) {
      ++stats_.send_failures;
      return false;
    }
    const std::vector<std::byte> frame = wire::encode_frame(wire::encode(command));
    if (!port_->write_all(frame, Clock::now() + std::chrono::milliseconds(50))) {
      ++stats_.send_failures;
      return false;
    }
    ++stats_.sent;
    return true;
  }

  void poll(std::vector<wire::RobotStatus>& statuses) override {
    if (!port_) {
      if (Clock::now() >= next_try_) try_connect();
      if (!port_) return;
    }
    buffer_.clear();
    const ReadStatus status = port_->read_some(buffer_);
    decoder_.feed(buffer_);
    while (auto payload = decoder_.next()) {
      const auto decoded = wire::decode_robot_status(*payload);
      if (decoded.ok()) {
        ++stats_.received;
        statuses.push_back(*decoded.value);
      } else {
        ++stats_.malformed;
      }
    }
    if (status == ReadStatus::kClosed) {
      port_.reset();
      ++stats_.disconnects;
      next_try_ = Clock::now() + retry_;
    }
  }

  [[nodiscard]] bool connected() const override { return port_.has_value(); }
  [[nodiscard]] int fd() const override { return port_ ? port_->fd() : -1; }
  [[nodiscard]] LinkStats stats() const override {
    LinkStats s = stats_;
    s.crc_errors = decoder_.stats().crc_errors;
    s.skipped_bytes = decoder_.stats().skipped_bytes;
    return s;
  }

 private:
  void try_connect() {
    try {
      port_.emplace(path_, baud_);
      decoder_.reset();
      ++stats_.connects;
    } catch (const Error&) {
      port_.reset();
      next_try_ = Clock::now() + retry_;
    }
  }

  std::filesystem::path path_;
  int baud_;
  std::chrono::milliseconds retry_;
  std::optional<SerialPort> port_;
  Clock::time_point next_try_{};
  wire::FrameDecoder decoder_;
  std::vector<std::byte> buffer_;
  LinkStats stats_;
};

class UdpLink final : public RobotLink {
 public:
  UdpLink(const Endpoint& robot, const Endpoint& local, std::chrono::milliseconds peer_timeout)
      : robot_(robot), peer_timeout_(peer_timeout), socket_(local) {}

  bool send(const wire::RobotCommand& command) override {
    if (socket_.send_to(wire::encode(command), robot_)) {
      ++stats_.sent;
      return true;
    }
    ++stats_.send_failures;
    return false;
  }

  void poll(std::vector<wire::RobotStatus>& statuses) override {
    queue_.clear();
    from_.clear();
    (void)socket_.drain(queue_, wire::kMaxPacketSize, &from_);
    for (std::size_t i = 0; i < queue_.size(); ++i) {
      if (from_[i] != robot_) {
        ++stats_.foreign;  // forged or stray: only the robot's own address and port may report
        continue;
      }
      const auto decoded = wire::decode_robot_status(queue_[i]);
      if (!decoded.ok()) {
        ++stats_.malformed;
        continue;
      }
      ++stats_.received;
      statuses.push_back(*decoded.value);
      if (!online()) ++stats_.connects;
      last_status_ = Clock::now();
    }
    const bool now_online = online();
    if (was_online_ && !now_online) ++stats_.disconnects;
    was_online_ = now_online;
  }

  [[nodiscard]] bool connected() const override { return online(); }
  [[nodiscard]] int fd() const override { return socket_.fd(); }
  [[nodiscard]] LinkStats stats() const override { return stats_; }

 private:
  [[nodiscard]] bool online() const {
    return last_status_ && Clock::now() - *last_status_ <= peer_timeout_;
  }

  Endpoint robot_;
  std::chrono::milliseconds peer_timeout_;
  UdpSocket socket_;
  std::optional<Clock::time_point> last_status_;
  bool was_online_ = false;
  std::vector<std::vector<std::byte>> queue_;
  std::vector<Endpoint> from_;
  LinkStats stats_;
};

}  // namespace

std::unique_ptr<RobotLink> make_serial_link(std::filesystem::path path, int baud,
                                            std::chrono::milliseconds retry) {
  return std::make_unique<SerialLink>(std::move(path), baud, retry);
}

std::unique_ptr<RobotLink> make_udp_link(const Endpoint& robot, const Endpoint& local,
                                         std::chrono::milliseconds peer_timeout) {
  return std::make_unique<UdpLink>(robot, local, peer_timeout);
}

std::unique_ptr<RobotLink> make_udp_link(const Endpoint& robot,
                                         std::chrono::milliseconds peer_timeout) {
  return make_udp_link(robot, Endpoint{.address = local_address_towards(robot), .port = 0},
                       peer_timeout);
}

PtyRobotPort::PtyRobotPort(std::filesystem::path link) : link_(std::move(link)) {
  reopen();
}

void PtyRobotPort::close() {
  if (pty_) ++stats_.disconnects;
  pty_.reset();
}

void PtyRobotPort::reopen() {
  pty_.reset();
  pty_.emplace(link_);
  decoder_.reset();
  ++stats_.connects;
}

void PtyRobotPort::poll(std::vector<wire::RobotCommand>& commands) {
  if (!pty_) return;
  buffer_.clear();
  (void)pty_->read_some(buffer_);
  decoder_.feed(buffer_);
  while (auto payload = decoder_.next()) {
    const auto decoded = wire::decode_robot_command(*payload);
    if (decoded.ok()) {
      ++stats_.received;
      commands.push_back(*decoded.value);
    } else {
      ++stats_.malformed;
    }
  }
}

void PtyRobotPort::send(const wire::RobotStatus& status) {
  if (!pty_) return;
  pty_->write_some(wire::encode_frame(wire::encode(status)));
  ++stats_.sent;
}

void PtyRobotPort::write_raw(std::span<const std::byte> bytes) {
  if (pty_) pty_->write_some(bytes);
}

LinkStats PtyRobotPort::stats() const {
  LinkStats s = stats_;
  s.crc_errors = decoder_.stats().crc_errors;
  s.skipped_bytes = decoder_.stats().skipped_bytes;
  return s;
}

UdpRobotPort::UdpRobotPort(const Endpoint& listen) : socket_(listen) {}

void UdpRobotPort::poll(std::vector<wire::RobotCommand>& commands) {
  // Commands are setpoints: each one replaces the previous, but all are decoded so that counts are
  // exact.
  while (true) {
    std::vector<std::byte> datagram;
    Endpoint from;
    if (!socket_.receive(datagram, &from, wire::kMaxPacketSize + 1)) break;
    const auto decoded = wire::decode_robot_command(datagram);
    if (!decoded.ok()) {
      ++stats_.malformed;
      continue;
    }
    ++stats_.received;
    peer_ = from;
    commands.push_back(*decoded.value);
  }
}

void UdpRobotPort::send(const wire::RobotStatus& status) {
  if (!peer_) return;
  if (socket_.send_to(wire::encode(status), *peer_)) {
    ++stats_.sent;
  } else {
    ++stats_.send_failures;
  }
}

}  // namespace ethoarena::ispace_io
