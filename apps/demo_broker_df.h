#pragma once
/// \file
/// `coral demo --broker-df df@PLATFORM,URL --http HOST:PORT` (issue 29, part 3): coral's broker
/// alone, on a platform of its own whose ACC is at --http, running the thesis' mission
/// (landmarks, then stations) with the robots it finds in another platform's directory — the
/// thesis' JADE robot agents (`agents.robot`) in a JADE platform, or `coral robot --jade-df`
/// robots registered there. It prints a timeline of the robots' answers and fails (exit 1) when
/// the mission does. With `--task any` it is the fleet's broker instead, allocating the landmarks
/// of the arena for --robots robots (envs::arena_for; the first --goals of them) by Contract Net
/// rounds to the remote robots: JADE ContractNetResponders, or `coral robot --jade-df
/// --contract-net` robots.

#include <chrono>
#include <string>

#include "transport/http_mtp/http_mtp.h"

namespace coral::apps {

struct BrokerDfDemo {
  std::string df;    ///< NAME@PLATFORM,ACC-URL of the remote DF (checked by the command line)
  std::string http;  ///< HOST:PORT of this platform's ACC
  transport::http_mtp::HttpMtpOptions mtp;  ///< its TLS (--tls-*)
  /// This platform's name: not the robots' (`coral robot --jade-df` agents are robotK@coral), or
  /// its messages to them would stay in this platform.
  std::string platform = "coral-broker";
  int robots = 2;
  bool contract_net = false;  ///< the fleet's broker (--task any)
  int goals = 0;              ///< with contract_net: 0, one per robot
  int search_depth = 0;       ///< max-depth of the robots' search (federated DFs from 1)
  std::chrono::seconds search_deadline{60};  ///< for the robots to be in the remote DF
  bool quiet = false;
};

/// Runs the mission; throws core::Error when it fails.
void run_broker_df_demo(const BrokerDfDemo& demo);

}  // namespace coral::apps
