#include "robots/sphero/ble_standin.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "robots/sphero/ble_link.h"

namespace coral::robots::sphero::testing {
namespace {

constexpr const char* kCharacteristic = "org.bluez.GattCharacteristic1";
constexpr const char* kDevice = "org.bluez.Device1";

}  // namespace

PrivateBus::PrivateBus() {
  char pattern[] = "/tmp/coral-dbus-XXXXXX";
  core::require(::mkdtemp(pattern) != nullptr,
                "cannot create a temporary folder for the private D-Bus bus");
  directory_ = pattern;
  const std::string socket = directory_ + "/bus";
  {
    std::ofstream conf(directory_ + "/bus.conf");
    conf << "<!DOCTYPE busconfig PUBLIC \"-//freedesktop//DTD D-Bus Bus Configuration 1.0//EN\"\n"
            " \"http://www.freedesktop.org/standards/dbus/1.0/busconfig.dtd\">\n"
            "<busconfig>\n  <type>session</type>\n  <listen>unix:path="
         << socket
         << "</listen>\n"
            "  <auth>EXTERNAL</auth>\n"
            "  <policy context=\"default\">\n    <allow send_destination=\"*\" "
            "eavesdrop=\"true\"/>\n"
            "    <allow eavesdrop=\"true\"/>\n    <allow own=\"*\"/>\n  </policy>\n</busconfig>\n";
  }
  int fds[2];
  core::require(::pipe(fds) == 0, "cannot create a pipe for dbus-daemon");
  const std::string config_arg = "--config-file=" + directory_ + "/bus.conf";
  const std::string print_arg = "--print-address=" + std::to_string(fds[1]);
  pid_ = ::fork();
  if (pid_ == 0) {
    ::close(fds[0]);
    ::execlp("dbus-daemon", "dbus-daemon", config_arg.c_str(), "--nofork", "--nosyslog",
             print_arg.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  std::string line;
  pollfd p{fds[0], POLLIN, 0};
  char buffer[512];
  while (line.find('\n') == std::string::npos && ::poll(&p, 1, 10000) > 0) {
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n <= 0) break;
    line.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  if (line.find('\n') == std::string::npos) {
    this->~PrivateBus();
    throw core::Error("dbus-daemon did not start", "install the Debian package dbus-daemon");
  }
  address_ = line.substr(0, line.find('\n'));
}

PrivateBus::~PrivateBus() {
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  if (!directory_.empty()) {
    std::error_code ignored;
    std::filesystem::remove_all(directory_, ignored);
    directory_.clear();
  }
}

FakeBluezSprk::FakeBluezSprk(const std::string& bus_address, const std::string& device_address)
    : device_path_("/org/bluez/hci0/dev_" + device_address) {
  connection_ = sdbus::createSessionBusConnectionWithAddress(bus_address);
  connection_->requestName("org.bluez");
  const std::vector<std::string> ids = {"a1", "a6", "bd", "b2", "bf"};
  // sd-bus serves org.freedesktop.DBus.ObjectManager.GetManagedObjects for the objects below.
  root_ = sdbus::createObject(*connection_, "/");
  root_->addObjectManager();

  device_ = sdbus::createObject(*connection_, device_path_);
  device_->registerMethod("Connect").onInterface(kDevice).implementedAs([this] {
    {
      std::lock_guard lock(mutex_);
      connected_ = true;
    }
    device_->emitPropertiesChangedSignal(kDevice, {"Connected", "ServicesResolved"});
  });
  device_->registerProperty("Connected").onInterface(kDevice).withGetter([this] {
    return connected();
  });
  device_->registerProperty("ServicesResolved").onInterface(kDevice).withGetter([this] {
    return connected();
  });
  device_->finishRegistration();

  for (std::size_t i = 0; i < ids.size(); ++i) {
    const std::string xx = ids[i];
    auto object =
        sdbus::createObject(*connection_, device_path_ + "/service000c/char" + std::to_string(i));
    object->registerMethod("WriteValue")
        .onInterface(kCharacteristic)
        .implementedAs(
            [this, xx](const std::vector<std::uint8_t>& value,
                       const std::map<std::string, sdbus::Variant>&) { on_write(xx, value); });
    object->registerMethod("StartNotify").onInterface(kCharacteristic).implementedAs([this, xx] {
      if (xx != "a6")
        throw sdbus::Error("org.bluez.Error.NotSupported",
                           "characteristic " + xx + " does not notify");
      std::lock_guard lock(mutex_);
      notifying_ = true;
    });
    object->registerProperty("UUID").onInterface(kCharacteristic).withGetter([xx] {
      return sprk_characteristic_uuid(xx);
    });
    object->registerProperty("Value").onInterface(kCharacteristic).withGetter([this] {
      std::lock_guard lock(mutex_);
      return response_value_;
    });
    object->finishRegistration();
    characteristics_.emplace_back(xx, std::move(object));
  }
  connection_->enterEventLoopAsync();
}

FakeBluezSprk::~FakeBluezSprk() { connection_->leaveEventLoop(); }

void FakeBluezSprk::on_write(const std::string& xx, const std::vector<std::uint8_t>& value) {
  std::vector<std::vector<std::uint8_t>> replies;
  {
    std::lock_guard lock(mutex_);
    if (!connected_) throw sdbus::Error("org.bluez.Error.NotConnected", "not connected");
    if (value.size() > 20)
      throw sdbus::Error("org.bluez.Error.InvalidValueLength", "more than 20 bytes");
    writes_.push_back({xx, value});
    // The SPRK+ listens to commands only once unlocked: anti-DoS, TX power, wake, in this order.
    if (writes_.size() == 3 && writes_[0].characteristic == "bd" &&
        writes_[0].value == std::vector<std::uint8_t>{'0', '1', '1', 'i', '3'} &&
        writes_[1].characteristic == "b2" && writes_[1].value == std::vector<std::uint8_t>{7} &&
        writes_[2].characteristic == "bf" && writes_[2].value == std::vector<std::uint8_t>{1}) {
      unlocked_ = true;
    }
    if (xx != "a1" || !unlocked_ || !notifying_) return;
    for (const Command& c : responder_.feed(value)) {
      if (auto r = responder_.answer(c)) replies.push_back(encode(*r));
    }
  }
  for (const auto& packet : replies) notify(packet);
}

void FakeBluezSprk::notify(const std::vector<std::uint8_t>& packet) {
  for (std::size_t i = 0; i < packet.size(); i += 20) {
    {
      std::lock_guard lock(mutex_);
      response_value_.assign(
          packet.begin() + static_cast<std::ptrdiff_t>(i),
          packet.begin() + static_cast<std::ptrdiff_t>(std::min(packet.size(), i + 20)));
    }
    for (auto& [xx, object] : characteristics_) {
      if (xx == "a6") object->emitPropertiesChangedSignal(kCharacteristic, {"Value"});
    }
  }
}

std::vector<GattWrite> FakeBluezSprk::writes() const {
  std::lock_guard lock(mutex_);
  return writes_;
}

bool FakeBluezSprk::notifying() const {
  std::lock_guard lock(mutex_);
  return notifying_;
}

bool FakeBluezSprk::connected() const {
  std::lock_guard lock(mutex_);
  return connected_;
}

}  // namespace coral::robots::sphero::testing
