/*
 * CnpInitiator - a JADE broker of the fleet's Contract Net (issue 29, part 5), written as a JADE
 * user would: it searches a DF for N agents of service type "robot", then runs one round of
 * jade.proto.ContractNetInitiator with them, in the fleet's contents (robots/agents/
 * fleet_content.h in coral; see CnpResponder.java): a cfp of the goals, each goal awarded to the
 * cheapest proposer not awarded yet (goals in order), the others rejected, and waits for the
 * informs. The robots may be coral robots registered in this JADE platform's DF (`coral robot
 * --jade-df ... --contract-net`) or JADE CnpResponders.
 *
 * Usage (JADE agent arguments): b:CnpInitiator(DF-NAME,DF-URL,N,GOALS)
 *   GOALS  x_y+x_y+...   the goals' coordinates, ids 0, 1, ... in that order
 *
 * It prints one JSON line and exits the JVM (status 0 when every goal was reached):
 *   {"robots":N,"proposals":P,"refusals":R,"round_ms":..,"informs":I,"all_informed_ms":..,
 *    "awards":["robot0@coral -> 0",...]}
 * round_ms runs from the cfp to the acceptances (every answer in), all_informed_ms to the last
 * inform; or {"error":"..."}.
 */
import jade.core.AID;
import jade.core.Agent;
import jade.core.behaviours.WakerBehaviour;
import jade.domain.DFService;
import jade.domain.FIPAAgentManagement.DFAgentDescription;
import jade.domain.FIPAAgentManagement.SearchConstraints;
import jade.domain.FIPAAgentManagement.ServiceDescription;
import jade.domain.FIPAException;
import jade.domain.FIPANames;
import jade.lang.acl.ACLMessage;
import jade.proto.ContractNetInitiator;
import java.util.ArrayList;
import java.util.Date;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.Vector;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

public class CnpInitiator extends Agent {
  private static final Pattern COST =
      Pattern.compile("\\(cost :goal (\\d+) :value ([-+0-9.eE]+)\\)");
  private AID df;
  private int n;
  private double[][] goals;
  private String cfpContent;
  private long started, awarded;
  private int proposals, refusals, informs;
  private final List<String> awards = new ArrayList<>();

  @Override
  protected void setup() {
    Object[] args = getArguments();
    df = new AID((String) args[0], AID.ISGUID);
    df.addAddresses((String) args[1]);
    n = Integer.parseInt((String) args[2]);
    String[] points = ((String) args[3]).split("\\+");
    goals = new double[points.length][];
    for (int g = 0; g < points.length; ++g) {
      String[] xy = points[g].split("_");
      goals[g] = new double[] {Double.parseDouble(xy[0]), Double.parseDouble(xy[1])};
    }
    search(System.currentTimeMillis() + 60000);
  }

  private void search(long until) {
    DFAgentDescription tpl = new DFAgentDescription();
    ServiceDescription sd = new ServiceDescription();
    sd.setType("robot");
    tpl.addServices(sd);
    SearchConstraints all = new SearchConstraints();
    all.setMaxResults(-1L);
    DFAgentDescription[] found;
    try {
      found = DFService.search(this, df, tpl, all);
    } catch (FIPAException e) {
      finish("{\"error\":\"search: " + e.getMessage().replace("\"", "'") + "\"}", 1);
      return;
    }
    if (found.length < n) {
      if (System.currentTimeMillis() > until) {
        finish("{\"error\":\"found " + found.length + " of " + n + " robots\"}", 1);
        return;
      }
      addBehaviour(new WakerBehaviour(this, 500) {  // search again in 0.5 s
        @Override
        protected void onWake() {
          search(until);
        }
      });
      return;
    }
    ACLMessage cfp = new ACLMessage(ACLMessage.CFP);
    for (int i = 0; i < n; ++i) cfp.addReceiver(found[i].getName());
    cfp.setProtocol(FIPANames.InteractionProtocol.FIPA_CONTRACT_NET);
    cfp.setLanguage("fipa-sl");
    cfp.setOntology("coral-arena");
    cfp.setReplyByDate(new Date(System.currentTimeMillis() + 10000));
    StringBuilder content = new StringBuilder("((reach :goals (sequence");
    for (int g = 0; g < goals.length; ++g)
      content.append(String.format(Locale.ROOT, " (goal :id %d :x %.3f :y %.3f)", g, goals[g][0],
                                   goals[g][1]));
    cfpContent = content.append(")))").toString();
    cfp.setContent(cfpContent);
    started = System.nanoTime();
    addBehaviour(new Round(this, cfp));
  }

  private class Round extends ContractNetInitiator {
    Round(Agent a, ACLMessage cfp) {
      super(a, cfp);
    }

    @Override
    protected void handleAllResponses(Vector responses, Vector acceptances) {
      Map<ACLMessage, double[]> costs = new HashMap<>();
      for (Object o : responses) {
        ACLMessage r = (ACLMessage) o;
        if (r.getPerformative() != ACLMessage.PROPOSE) {
          ++refusals;
          continue;
        }
        ++proposals;
        double[] c = new double[goals.length];
        java.util.Arrays.fill(c, Double.POSITIVE_INFINITY);
        Matcher m = COST.matcher(r.getContent());
        while (m.find()) c[Integer.parseInt(m.group(1))] = Double.parseDouble(m.group(2));
        costs.put(r, c);
      }
      Set<ACLMessage> taken = new HashSet<>();
      for (int g = 0; g < goals.length; ++g) {
        ACLMessage best = null;
        for (Map.Entry<ACLMessage, double[]> e : costs.entrySet())
          if (!taken.contains(e.getKey()) && (best == null || e.getValue()[g] < costs.get(best)[g]))
            best = e.getKey();
        if (best == null) break;
        taken.add(best);
        ACLMessage accept = best.createReply();
        accept.setPerformative(ACLMessage.ACCEPT_PROPOSAL);
        accept.setContent(String.format(Locale.ROOT, "((reach :goal (goal :id %d :x %.3f :y %.3f)))",
                                        g, goals[g][0], goals[g][1]));
        acceptances.add(accept);
        awards.add("\"" + best.getSender().getName() + " -> " + g + "\"");
      }
      for (ACLMessage r : costs.keySet()) {
        if (taken.contains(r)) continue;
        ACLMessage reject = r.createReply();
        reject.setPerformative(ACLMessage.REJECT_PROPOSAL);
        reject.setContent(cfpContent);  // the cfp's goals, echoed
        acceptances.add(reject);
      }
      awarded = System.nanoTime();
    }

    @Override
    protected void handleInform(ACLMessage inform) {
      ++informs;
    }

    @Override
    protected void handleAllResultNotifications(Vector results) {
      long done = System.nanoTime();
      finish(String.format(Locale.ROOT,
                           "{\"robots\":%d,\"proposals\":%d,\"refusals\":%d,\"round_ms\":%.1f,"
                               + "\"informs\":%d,\"all_informed_ms\":%.1f,\"awards\":[%s]}",
                           n, proposals, refusals, (awarded - started) / 1e6, informs,
                           (done - started) / 1e6, String.join(",", awards)),
             informs == goals.length ? 0 : 1);
    }
  }

  private void finish(String json, int status) {
    System.out.println(json);
    System.out.flush();
    System.exit(status);
  }
}
