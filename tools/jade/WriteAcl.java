// Writes ACL messages with JADE's own StringACLCodec and reads each back with JADE, so that
// coral's reader can be tested against the exact bytes JADE puts on the wire (data/jade_string_acl.txt).
//
// Build and run against a JADE built from its public source (JADE_HOME holds jade.jar):
//   javac -cp "$JADE_HOME/jade.jar" -d /tmp/writeacl tools/jade/WriteAcl.java
//   java -cp "$JADE_HOME/jade.jar:/tmp/writeacl" WriteAcl > data/jade_string_acl.txt
//
// Output: one JSON object a line, {"content": C, "acl": A, "jade_reads_back": B}: C is the content
// the message was given, A the bytes JADE wrote (UTF-8), B whether JADE parsed A back to a message
// with content C. The contents are every string of up to four characters over a small alphabet
// chosen to stress quoting (letter, backslash, quote, space, parenthesis, a non-ASCII letter).
import jade.core.AID;
import jade.lang.acl.ACLMessage;
import jade.lang.acl.StringACLCodec;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;

public class WriteAcl {
  private static final String ALPHABET = "a\\\" )\u00e9";

  public static void main(String[] args) throws Exception {
    PrintStream out = new PrintStream(System.out, true, "UTF-8");
    List<String> contents = new ArrayList<>();
    contents.add("");
    for (int length = 1; length <= 4; ++length) grow("", length, contents);
    contents.add("C:\\temp\\");
    contents.add("path\\\\");
    contents.add("(done (action x))\\");
    StringACLCodec codec = new StringACLCodec();
    for (String content : contents) {
      ACLMessage message = new ACLMessage(ACLMessage.INFORM);
      AID sender = new AID("ping0@jade", AID.ISGUID);
      sender.addAddresses("http://127.0.0.1:7778/acc");
      message.setSender(sender);
      message.addReceiver(new AID("coral@coral", AID.ISGUID));
      message.setContent(content);
      message.setConversationId("c1");
      message.setProtocol("fipa-request");
      byte[] bytes = codec.encode(message, "UTF-8");
      boolean readsBack;
      try {
        ACLMessage again = codec.decode(bytes, "UTF-8");
        readsBack = content.equals(again.getContent());
      } catch (Exception e) {
        readsBack = false;
      }
      out.println("{\"content\": " + json(content) + ", \"acl\": "
          + json(new String(bytes, StandardCharsets.UTF_8)) + ", \"jade_reads_back\": " + readsBack + "}");
    }
  }

  private static void grow(String prefix, int length, List<String> out) {
    if (prefix.length() == length) {
      out.add(prefix);
      return;
    }
    for (char c : ALPHABET.toCharArray()) grow(prefix + c, length, out);
  }

  private static String json(String s) {
    StringBuilder b = new StringBuilder("\"");
    for (char c : s.toCharArray()) {
      if (c == '"' || c == '\\') b.append('\\').append(c);
      else if (c == '\n') b.append("\\n");
      else if (c == '\r') b.append("\\r");
      else if (c == '\t') b.append("\\t");
      else if (c < 0x20 || c > 0x7e) b.append(String.format("\\u%04x", (int) c));
      else b.append(c);
    }
    return b.append('"').toString();
  }
}
