// coral sphero encode|decode: the Sphero API v1 codec of robots/sphero on the command line
// (SPEC §6.2).

#include <iostream>

#include "apps/command.h"
#include "core/error.h"
#include "robots/sphero/commands.h"
#include "robots/sphero/describe.h"
#include "robots/sphero/packet.h"

namespace coral::apps {
namespace {

namespace sphero = robots::sphero;

struct EncodeOptions {
  std::string command;
  std::vector<std::string> args;
  int seq = 0;  // the SDK's sequence counter starts at 0 (its first packet, ping, has seq 0)
  std::string sop2 = "FF";
  bool json = false;
};

struct DecodeOptions {
  std::vector<std::string> hex;
  std::string as;
  bool json = false;
};

void run_encode(const EncodeOptions& o) {
  sphero::Command command;
  try {
    command = sphero::command_from_words(o.command, o.args);
    const sphero::Bytes sop2 = sphero::from_hex(o.sop2);
    core::require(
        sop2.size() == 1 && sop2[0] >= 0xFC, "--sop2 '" + o.sop2 + "' is not one byte 0xFC..0xFF",
        "FF: answer and reset the inactivity timer; FE: reset only; FD: answer only; FC: neither");
    command.sop2 = sop2[0];
  } catch (const core::Error& e) {
    throw CLI::ValidationError(o.command, e.what());
  }
  command.seq = static_cast<std::uint8_t>(o.seq);
  const sphero::Bytes packet = sphero::encode(command);
  if (o.json) {
    std::cout << core::Json{{"command", o.command},
                            {"sop2", command.sop2},
                            {"did", command.did},
                            {"cid", command.cid},
                            {"seq", command.seq},
                            {"data", sphero::to_hex(command.data)},
                            {"packet", sphero::to_hex(packet)}}
                     .dump()
              << "\n";
  } else {
    std::cout << sphero::to_hex(packet) << "\n";
  }
}

void run_decode(const DecodeOptions& o) {
  sphero::ResponseKind kind;
  try {
    kind = sphero::response_kind_from_name(o.as);
  } catch (const core::Error& e) {
    throw CLI::ValidationError("--as", e.what());
  }
  std::string text;
  for (const auto& h : o.hex) text += h + " ";
  const sphero::Bytes bytes = sphero::from_hex(text);
  core::require(!bytes.empty(), "no bytes to decode",
                "give the packet as hex, e.g. 'FF FF 00 05 01 F9'");
  // Consecutive packets; any malformed one is an error (a stream would skip it, a user wants to
  // know).
  std::size_t offset = 0;
  while (offset < bytes.size()) {
    const auto rest = std::span(bytes).subspan(offset);
    std::size_t total = rest.size();
    if (rest.size() >= 5 && rest[0] == sphero::kSop1) {
      if (rest[1] == sphero::kSop2Response) total = 5 + std::size_t{rest[4]};
      if (rest[1] == sphero::kSop2Async) total = 5 + ((std::size_t{rest[3]} << 8) | rest[4]);
    }
    total = std::min(total, rest.size());
    if (total < rest.size() && total < 6) total = rest.size();  // DLEN 0: let the decoder explain
    const sphero::Message message = sphero::decode_message(rest.first(total));
    if (o.json) {
      std::cout << sphero::describe_json(message, kind).dump() << "\n";
    } else {
      std::cout << sphero::describe_text(message, kind) << "\n";
    }
    offset += total;
  }
}

void setup_sphero(CLI::App& root) {
  CLI::App& group = command_group(root, "sphero", "the Sphero API v1 codec (SPEC §6.2)");
  auto e = std::make_shared<EncodeOptions>();
  CLI::App* encode = group.add_subcommand(
      "encode", "print the packet of a command as hex bytes, with the official SDK's defaults");
  encode->footer("Commands:\n" + sphero::command_usage() +
                 "Numbers are decimal (or hex with 0x); raw takes hex bytes.");
  encode->add_option("command", e->command, "the command (see below)")->required();
  encode->add_option("args", e->args, "its arguments");
  encode->add_option("--seq", e->seq, "sequence number (default 0, the SDK's first)")
      ->check(CLI::Range(0, 255));
  encode->add_option("--sop2", e->sop2,
                     "SOP2 byte in hex (default FF: answer + reset the inactivity timer)");
  encode->add_flag("--json", e->json, "print the fields and the packet as JSON");
  encode->callback([e] { run_encode(*e); });

  auto d = std::make_shared<DecodeOptions>();
  CLI::App* decode =
      group.add_subcommand("decode", "parse responses and asynchronous messages given as hex");
  decode
      ->add_option("hex", d->hex,
                   "the bytes, e.g. 'FF FF 00 05 01 F9' (several packets may follow each other)")
      ->required();
  decode->add_option("--as", d->as,
                     "interpret response data as the answer to: version or power-state");
  decode->add_flag("--json", d->json, "print each message as one JSON object per line");
  decode->callback([d] { run_decode(*d); });
}

}  // namespace

CORAL_REGISTER_COMMAND("sphero", setup_sphero);

}  // namespace coral::apps
