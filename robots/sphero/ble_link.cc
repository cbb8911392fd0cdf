#include "robots/sphero/ble_link.h"

#include <sdbus-c++/sdbus-c++.h>

#include "core/error.h"

namespace coral::robots::sphero {
namespace {

constexpr const char* kDevice = "org.bluez.Device1";
constexpr const char* kCharacteristic = "org.bluez.GattCharacteristic1";
constexpr const char* kProperties = "org.freedesktop.DBus.Properties";
constexpr const char* kObjectManager = "org.freedesktop.DBus.ObjectManager";

using ManagedObjects =
    std::map<sdbus::ObjectPath, std::map<std::string, std::map<std::string, sdbus::Variant>>>;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::string sprk_characteristic_uuid(const std::string& xx) {
  return "22bb746f-2b" + lower(xx) + "-7554-2d6f-726568705327";
}

BleSpheroLink::BleSpheroLink(sim::Clock& clock, BleConfig config)
    : SpheroLink(clock, config.link), config_(std::move(config)) {
  core::require(!config_.device_path.empty(), "BLE link needs the device's D-Bus object path",
                "e.g. /org/bluez/hci0/dev_C4_2E_5A_7B_11_22");
  const std::string where = "BLE device " + config_.device_path;
  try {
    connection_ = config_.bus_address.empty()
                      ? sdbus::createSystemBusConnection()
                      : sdbus::createSessionBusConnectionWithAddress(config_.bus_address);
    device_ = sdbus::createProxy(*connection_, config_.service, config_.device_path);
    // ServicesResolved arrives by PropertiesChanged once GATT discovery ends.
    bool resolved = false;
    device_->uponSignal("PropertiesChanged")
        .onInterface(kProperties)
        .call([this, &resolved](const std::string& interface,
                                const std::map<std::string, sdbus::Variant>& changed,
                                const std::vector<std::string>&) {
          if (interface != kDevice) return;
          const auto it = changed.find("ServicesResolved");
          if (it == changed.end()) return;
          std::lock_guard lock(mutex_);
          resolved = it->second.get<bool>();
          arrived_.notify_all();
        });
    device_->finishRegistration();
    connection_->enterEventLoopAsync();
    device_->callMethod("Connect").onInterface(kDevice).withTimeout(config_.connect_timeout);
    const bool now_resolved =
        device_->getProperty("ServicesResolved").onInterface(kDevice).get<bool>();
    {
      std::unique_lock lock(mutex_);
      resolved = resolved || now_resolved;
      arrived_.wait_for(lock, config_.connect_timeout, [&] { return resolved; });
      core::require(resolved, where + ": GATT services not resolved within the connect timeout");
    }
    device_->unregisterSignalHandler(kProperties, "PropertiesChanged");
    find_characteristics();
    // Notifications first, so no reply is lost; then the SPRK+ unlock sequence.
    sdbus::IProxy& responses = *proxies_.at("a6");
    responses.uponSignal("PropertiesChanged")
        .onInterface(kProperties)
        .call([this](const std::string& interface,
                     const std::map<std::string, sdbus::Variant>& changed,
                     const std::vector<std::string>&) {
          if (interface != kCharacteristic) return;
          if (const auto it = changed.find("Value"); it != changed.end())
            on_notification(it->second.get<std::vector<std::uint8_t>>());
        });
    responses.finishRegistration();
    responses.callMethod("StartNotify").onInterface(kCharacteristic);
    write_to("bd", {'0', '1', '1', 'i', '3'});
    write_to("b2", {7});
    write_to("bf", {1});
  } catch (const sdbus::Error& e) {
    throw core::Error(where + ": " + e.getName() + ": " + e.getMessage(),
                      "is the robot on, in range and paired? (bluetoothctl)");
  }
}

BleSpheroLink::~BleSpheroLink() {
  if (connection_) connection_->leaveEventLoop();
}

void BleSpheroLink::find_characteristics() {
  const std::unique_ptr<sdbus::IProxy> root =
      sdbus::createProxy(*connection_, config_.service, "/");
  ManagedObjects objects;
  root->callMethod("GetManagedObjects").onInterface(kObjectManager).storeResultsTo(objects);
  for (const auto& [path, interfaces] : objects) {
    if (path.rfind(config_.device_path + "/", 0) != 0) continue;
    const auto it = interfaces.find(kCharacteristic);
    if (it == interfaces.end() || !it->second.count("UUID")) continue;
    const std::string uuid = lower(it->second.at("UUID").get<std::string>());
    for (const char* xx : {"a1", "a6", "bd", "b2", "bf"}) {
      if (uuid == sprk_characteristic_uuid(xx)) paths_[xx] = path;
    }
  }
  for (const char* xx : {"a1", "a6", "bd", "b2", "bf"}) {
    core::require(paths_.count(xx) == 1,
                  "BLE device " + config_.device_path + " has no characteristic " +
                      sprk_characteristic_uuid(xx),
                  "is it a Sphero SPRK+ (or BB-8, Ollie)?");
    proxies_[xx] = sdbus::createProxy(*connection_, config_.service, paths_[xx]);
  }
}

const std::string& BleSpheroLink::characteristic_path(const std::string& xx) const {
  return paths_.at(xx);
}

void BleSpheroLink::write_to(const std::string& xx, const std::vector<std::uint8_t>& bytes) {
  const std::map<std::string, sdbus::Variant> options;
  proxies_.at(xx)
      ->callMethod("WriteValue")
      .onInterface(kCharacteristic)
      .withArguments(bytes, options);
}

void BleSpheroLink::write(std::span<const std::uint8_t> piece) {
  try {
    write_to("a1", std::vector<std::uint8_t>(piece.begin(), piece.end()));
  } catch (const sdbus::Error& e) {
    throw core::Error("BLE write to " + config_.device_path + " failed: " + e.getName() + ": " +
                      e.getMessage());
  }
}

void BleSpheroLink::on_notification(const std::vector<std::uint8_t>& value) {
  std::lock_guard lock(mutex_);
  parser_.feed(value);
  while (auto m = parser_.next()) inbox_.push_back(std::move(*m));
  arrived_.notify_all();
}

std::optional<Message> BleSpheroLink::receive_message(sim::SimTime timeout) {
  std::unique_lock lock(mutex_);
  arrived_.wait_for(lock, timeout, [&] { return !inbox_.empty(); });
  if (inbox_.empty()) return std::nullopt;
  Message m = std::move(inbox_.front());
  inbox_.pop_front();
  return m;
}

std::size_t BleSpheroLink::malformed() const {
  std::lock_guard lock(mutex_);
  return parser_.malformed();
}

}  // namespace coral::robots::sphero
