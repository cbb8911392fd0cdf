"""coral.acl: FIPA ACL text to dicts and back, on the messages JADE's own codec wrote
(data/jade_string_acl.txt), and parse errors that name the byte offset."""
import json

import pytest

import coral
from coral import acl


def test_parse_gives_the_fields():
    message = acl.parse('(INFORM :sender (agent-identifier :name ping@jade :addresses '
                        '(sequence http://127.0.0.1:7778/acc)) :receiver (set (agent-identifier '
                        ':name me@coral)) :content "pong" :conversation-id c1 :X-seq 3)')
    assert message == {"performative": "inform", "content": "pong", "conversation_id": "c1",
                       "sender": {"name": "ping@jade", "addresses": ["http://127.0.0.1:7778/acc"]},
                       "receivers": [{"name": "me@coral"}], "user_defined": {"X-seq": "3"}}


def test_format_and_parse_round_trip_every_jade_message(data_dir):
    checked = 0
    for line in (data_dir / "jade_string_acl.txt").read_text().splitlines():
        record = json.loads(line)
        if not record["jade_reads_back"]:
            continue
        message = acl.parse(record["acl"])
        assert message["content"] == record["content"]
        assert acl.parse(acl.format(message)) == message
        checked += 1
    assert checked > 1000
    text = acl.format({"performative": "request", "receivers": [{"name": "robot1@coral"}],
                       "content": "(go (landmark 1))", "protocol": "fipa-request"})
    assert text.startswith("(request ") and acl.parse(text)["content"] == "(go (landmark 1))"
    assert acl.parse_all(text + "\n" + text) == [acl.parse(text)] * 2


def test_parse_errors_name_the_byte_offset():
    text = '(inform :sender (agent-identifier :name a@p) :content "unterminated)'
    with pytest.raises(acl.ParseError) as error:
        acl.parse('(inform :content "x" :language)')
    assert error.value.offset == 30 and str(error.value).startswith("byte offset 30:")
    assert isinstance(error.value, coral.Error) and isinstance(error.value, ValueError)
    with pytest.raises(acl.ParseError, match=r"^byte offset \d+"):
        acl.parse(text)
    with pytest.raises(acl.ParseError, match="byte offset 0"):
        acl.parse("inform")


def test_format_errors_name_the_key():
    with pytest.raises(coral.Error, match='"shout" is not a FIPA communicative act'):
        acl.format({"performative": "shout"})
    with pytest.raises(coral.Error, match='unknown key "contnet"'):
        acl.format({"performative": "inform", "contnet": "x"})
    with pytest.raises(coral.Error, match="message.receivers\\[0\\] has no \"name\""):
        acl.format({"performative": "inform", "receivers": [{"addresses": []}]})
    with pytest.raises(TypeError, match="str or bytes"):
        acl.parse(42)
