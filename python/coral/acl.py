"""FIPA ACL messages in their string form (SC00070, as JADE writes them) to dicts and back::

    message = coral.acl.parse('(inform :sender (agent-identifier :name a@p) :content "hi")')
    message["performative"], message["sender"]["name"], message["content"]
    text = coral.acl.format({"performative": "request", "receivers": [{"name": "b@p"}],
                             "content": "(go)"})

The dict's keys: performative (required), sender and receivers / reply_to (AIDs: {"name",
"addresses", "resolvers", "user_defined"}), content, language, encoding, ontology, protocol,
conversation_id, reply_with, in_reply_to, reply_by (SC00070 date text) and user_defined
({"X-...": text}); parameters that are not set are left out. ``format`` writes the canonical
form (lower-case performative, parameters in a fixed order), which ``parse`` reads back to the
same dict.

Malformed text raises ParseError (a coral.Error, so a ValueError) whose message starts with the
byte offset of the fault ("byte offset 17: ...") and whose ``offset`` attribute is that offset.
A dict with an unknown key, an unknown performative or a wrong type raises coral.Error naming
the key.
"""
from coral._coral.acl import ParseError, parse_all
from coral._coral.acl import format as _format
from coral._coral.acl import parse as _parse


def parse(text):
    """The one ACL message of `text` (str or bytes) as a dict."""
    return _parse(text)


def format(message):  # noqa: A001 (the issue's name for it)
    """The canonical string form of a message dict."""
    return _format(message)


__all__ = ["ParseError", "format", "parse", "parse_all"]
