#pragma once
/// \file
/// `BleSpheroLink`: a SPRK+ over Bluetooth Low Energy through BlueZ's D-Bus API (sdbus-c++).
/// Connects the device (org.bluez.Device1.Connect), waits for its GATT services, unlocks the
/// robot as SPEC §6.2 says — ASCII "011i3" to the anti-DoS characteristic (…2bbd…), 7 to TX power
/// (…2bb2…), 1 to wake (…2bbf…) — subscribes to notifications of the response characteristic
/// (…2ba6…, via PropertiesChanged of its Value) and writes commands to …2ba1…, at most 20 bytes
/// a write and about 60 ms apart (`SpheroLink`).

#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "robots/sphero/sphero_link.h"

namespace sdbus {
class IConnection;
class IProxy;
}  // namespace sdbus

namespace coral::robots::sphero {

/// The UUID of the SPRK+ characteristic `xx` ("a1", "a6", "bd", "b2", "bf"):
/// 22bb746f-2bxx-7554-2d6f-726568705327.
std::string sprk_characteristic_uuid(const std::string& xx);

/// Where the robot is on D-Bus.
struct BleConfig {
  /// D-Bus address of the bus; empty = the system bus (where BlueZ lives). Tests give a private
  /// bus ("unix:path=…").
  std::string bus_address;
  std::string service = "org.bluez";
  /// The device object, e.g. /org/bluez/hci0/dev_C4_2E_5A_7B_11_22.
  std::string device_path;
  std::chrono::milliseconds connect_timeout{10000};
  LinkConfig link;
};

/// The BLE link. The constructor connects and unlocks; throws `core::Error` naming the step
/// that failed (connect, services, a characteristic missing, a write refused).
class BleSpheroLink : public SpheroLink {
 public:
  BleSpheroLink(sim::Clock& clock, BleConfig config);
  ~BleSpheroLink() override;
  std::size_t malformed() const override;
  /// The object path of characteristic `xx` on this device.
  const std::string& characteristic_path(const std::string& xx) const;

 protected:
  void write(std::span<const std::uint8_t> piece) override;
  std::optional<Message> receive_message(sim::SimTime timeout) override;

 private:
  void find_characteristics();
  void write_to(const std::string& xx, const std::vector<std::uint8_t>& bytes);
  void on_notification(const std::vector<std::uint8_t>& value);

  BleConfig config_;
  std::unique_ptr<sdbus::IConnection> connection_;
  std::unique_ptr<sdbus::IProxy> device_;
  std::map<std::string, std::string> paths_;                       // "a1" → object path
  std::map<std::string, std::unique_ptr<sdbus::IProxy>> proxies_;  // "a1" → proxy
  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  MessageParser parser_;
  std::deque<Message> inbox_;
};

}  // namespace coral::robots::sphero
