/// \file
/// `_coral.acl`: the FIPA ACL string codec (acl/string_codec.h) with messages as dicts (the JSON
/// view of acl/acl_json.h: "performative", "sender", "receivers", "content", …). Parse errors
/// raise `ParseError` (a coral.Error) whose message and `offset` give the byte offset of the
/// fault.

#include <pybind11/pybind11.h>

#include "acl/acl_json.h"
#include "acl/lexer.h"
#include "acl/string_codec.h"
#include "python/bindings.h"
#include "python/json_convert.h"

namespace py = pybind11;

namespace coral::python {
namespace {

// The text of `value`: a str (its UTF-8), or bytes as they are (byte-length strings may hold
// any byte).
std::string text_of(const py::handle& value) {
  if (py::isinstance<py::bytes>(value)) return value.cast<std::string>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  throw py::type_error("ACL text is a str or bytes, not a " +
                       py::str(value.get_type().attr("__name__")).cast<std::string>());
}

}  // namespace

void bind_acl(py::module_& m, py::handle error) {
  static py::exception<acl::ParseError> parse_error(m, "ParseError", error.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const acl::ParseError& e) {
      py::object error = py::handle(parse_error.ptr())(py::str(e.what()));
      error.attr("offset") = e.offset();
      PyErr_SetObject(parse_error.ptr(), error.ptr());
    }
  });
  m.def(
      "parse",
      [](const py::handle& text) {
        return to_python(acl::to_json(acl::parse_message(text_of(text))));
      },
      py::arg("text"), "One ACL message (SC00070 string form) as a dict");
  m.def(
      "parse_all",
      [](const py::handle& text) {
        const std::string input = text_of(text);
        acl::MessageReader reader(input);
        py::list out;
        while (!reader.at_end()) out.append(to_python(acl::to_json(reader.next())));
        return out;
      },
      py::arg("text"), "Every ACL message of a text, one after another, as dicts");
  m.def(
      "format",
      [](const py::dict& message) {
        return acl::serialize_message(
            acl::message_from_json(to_json(message, "message"), "message"));
      },
      py::arg("message"), "The canonical SC00070 string form of a message dict");
}

}  // namespace coral::python
