#pragma once
/// \file
/// Test support for the BLE link, never used against real hardware: a private D-Bus bus (Debian's
/// dbus-daemon started with its own configuration on a unix socket in a temporary folder, stopped
/// by the destructor) and a stand-in for BlueZ with one SPRK+ on it (Device1 with Connect,
/// GattCharacteristic1 objects with WriteValue/StartNotify and a Value that changes through
/// PropertiesChanged). The stand-in records every GATT write and answers commands as a SPRK+.

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <sdbus-c++/sdbus-c++.h>

#include "robots/sphero/robot_responder.h"

namespace coral::robots::sphero::testing {

/// A dbus-daemon of our own; `address()` is its D-Bus address.
class PrivateBus {
 public:
  /// Starts the daemon and waits (on its --print-address pipe) until it listens; throws
  /// `core::Error` if dbus-daemon is missing or fails.
  PrivateBus();
  ~PrivateBus();
  PrivateBus(const PrivateBus&) = delete;
  PrivateBus& operator=(const PrivateBus&) = delete;
  const std::string& address() const { return address_; }

 private:
  std::string directory_, address_;
  int pid_ = -1;
};

/// One GATT write the stand-in received.
struct GattWrite {
  std::string characteristic;  ///< short id: "a1", "bd", …
  std::vector<std::uint8_t> value;
};

/// BlueZ with one SPRK+ at /org/bluez/hci0/dev_<address>.
class FakeBluezSprk {
 public:
  FakeBluezSprk(const std::string& bus_address,
                const std::string& device_address = "C4_2E_5A_7B_11_22");
  ~FakeBluezSprk();
  const std::string& device_path() const { return device_path_; }
  /// Every write, in order.
  std::vector<GattWrite> writes() const;
  /// Whether StartNotify was called on the response characteristic before the first command.
  bool notifying() const;
  bool connected() const;
  /// Sends an asynchronous message as a notification (e.g. a collision).
  void notify(const std::vector<std::uint8_t>& packet);

 private:
  void on_write(const std::string& xx, const std::vector<std::uint8_t>& value);

  std::unique_ptr<sdbus::IConnection> connection_;
  std::unique_ptr<sdbus::IObject> root_, device_;
  std::vector<std::pair<std::string, std::unique_ptr<sdbus::IObject>>> characteristics_;
  std::string device_path_;
  mutable std::mutex mutex_;
  std::vector<GattWrite> writes_;
  std::vector<std::uint8_t> response_value_;
  bool notifying_ = false, connected_ = false, unlocked_ = false;
  RobotResponder responder_;
};

}  // namespace coral::robots::sphero::testing
