/*
 * DfProbe - a small JADE agent that uses another platform's DF through JADE's own DFService
 * (issue 29: JADE agents in coral's DF): register, search, a timed series of searches, then
 * deregister and search again.
 *
 * Usage (JADE agent arguments on the jade.Boot command line):
 *
 *   probe:DfProbe(df-aid-name,df-url,count)
 *
 *   df-aid-name  full name of the remote DF, e.g. df@coral
 *   df-url       its platform's ACC, e.g. http://127.0.0.1:7790/acc
 *   count        number of timed searches
 *
 * It registers itself as a service of type "robot" named after it, searches the remote DF for
 * that type, times `count` more searches (System.nanoTime around DFService.search), then `count`
 * deregister / register pairs, deregisters, and searches once more. It prints one JSON line:
 *
 *   {"registered":true,"found":[names with their first address],"p50_us":..,"p99_us":..,
 *    "register_p50_us":..,"register_p99_us":..,"deregister_p50_us":..,"deregister_p99_us":..,
 *    "after_deregister":[names]}
 *
 * (p50_us and p99_us are the searches'.)
 *
 * or {"error":"..."} naming the step that failed, and exits the JVM (status 0 on success, 1 on
 * an error).
 */
import jade.core.AID;
import jade.core.Agent;
import jade.domain.DFService;
import jade.domain.FIPAAgentManagement.DFAgentDescription;
import jade.domain.FIPAAgentManagement.ServiceDescription;
import jade.domain.FIPAException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Iterator;
import java.util.List;

public class DfProbe extends Agent {
  private static String names(DFAgentDescription[] found) {
    List<String> out = new ArrayList<>();
    for (DFAgentDescription d : found) {
      Iterator<?> addresses = d.getName().getAllAddresses();
      String first = addresses.hasNext() ? " " + addresses.next() : "";
      out.add("\"" + d.getName().getName() + first + "\"");
    }
    return "[" + String.join(",", out) + "]";
  }

  /** Nearest rank of a sorted array. */
  private static long rank(long[] sorted, double q) {
    return sorted.length > 0 ? sorted[(int) Math.ceil(q * sorted.length) - 1] : 0;
  }

  private static DFAgentDescription robots() {
    DFAgentDescription tpl = new DFAgentDescription();
    ServiceDescription sd = new ServiceDescription();
    sd.setType("robot");
    tpl.addServices(sd);
    return tpl;
  }

  @Override
  protected void setup() {
    Object[] args = getArguments();
    AID df = new AID((String) args[0], AID.ISGUID);
    df.addAddresses((String) args[1]);
    int count = Integer.parseInt((String) args[2]);
    String step = "register";
    int status = 1;
    try {
      DFAgentDescription dfd = new DFAgentDescription();
      dfd.setName(getAID());
      ServiceDescription sd = new ServiceDescription();
      sd.setType("robot");
      sd.setName(getLocalName());
      dfd.addServices(sd);
      DFService.register(this, df, dfd);
      step = "search";
      String found = names(DFService.search(this, df, robots()));
      long[] us = new long[count];
      for (int i = 0; i < count; ++i) {
        long t0 = System.nanoTime();
        DFService.search(this, df, robots());
        us[i] = (System.nanoTime() - t0) / 1000;
      }
      Arrays.sort(us);
      step = "deregister / register pairs";
      long[] reg = new long[count];
      long[] dereg = new long[count];
      for (int i = 0; i < count; ++i) {
        long t0 = System.nanoTime();
        DFService.deregister(this, df);
        long t1 = System.nanoTime();
        DFService.register(this, df, dfd);
        dereg[i] = (t1 - t0) / 1000;
        reg[i] = (System.nanoTime() - t1) / 1000;
      }
      Arrays.sort(reg);
      Arrays.sort(dereg);
      step = "deregister";
      DFService.deregister(this, df);
      step = "search after deregister";
      String after = names(DFService.search(this, df, robots()));
      System.out.println("{\"registered\":true,\"found\":" + found + ",\"p50_us\":"
          + rank(us, 0.50) + ",\"p99_us\":" + rank(us, 0.99) + ",\"register_p50_us\":"
          + rank(reg, 0.50) + ",\"register_p99_us\":" + rank(reg, 0.99)
          + ",\"deregister_p50_us\":" + rank(dereg, 0.50) + ",\"deregister_p99_us\":"
          + rank(dereg, 0.99) + ",\"after_deregister\":" + after + "}");
      status = 0;
    } catch (FIPAException e) {
      System.out.println("{\"error\":\"" + step + ": " + e.getMessage().replace("\"", "'") + "\"}");
    }
    System.out.flush();
    System.exit(status);
  }
}
