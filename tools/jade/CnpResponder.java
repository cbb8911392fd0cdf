/*
 * CnpResponder - a JADE robot agent of the fleet's Contract Net (issue 29, part 5), written as a
 * JADE user would: jade.proto.ContractNetResponder, registered in its own platform's DF as a
 * service of type "robot" speaking fipa-contract-net. It speaks the fleet's contents
 * (robots/agents/fleet_content.h in coral):
 *
 *   cfp              ((reach :goals (sequence (goal :id 3 :x 120 :y 40) ...)))
 *   propose          ((costs (sequence (cost :goal 3 :value 95.2) ...)))   its distance to each
 *   refuse           ((busy "driving to goal 3"))
 *   accept-proposal  ((reach :goal (goal :id 3 :x 120 :y 40)))
 *   inform           ((done (reach :goal (goal :id 3 :x 120 :y 40))))
 *
 * Accepted, it "drives" at SPEED units per second (the thesis' robots wait as they move: it
 * waits distance / SPEED) and informs; it then stands at the goal.
 *
 * Usage (JADE agent arguments): r1:CnpResponder(X,Y[,SPEED])   SPEED defaults to 40.
 */
import jade.core.Agent;
import jade.domain.DFService;
import jade.domain.FIPAAgentManagement.DFAgentDescription;
import jade.domain.FIPAAgentManagement.ServiceDescription;
import jade.domain.FIPAException;
import jade.domain.FIPANames;
import jade.lang.acl.ACLMessage;
import jade.lang.acl.MessageTemplate;
import jade.proto.ContractNetResponder;
import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

public class CnpResponder extends Agent {
  private static final Pattern GOAL =
      Pattern.compile("\\(goal :id (\\d+) :x ([-+0-9.eE]+) :y ([-+0-9.eE]+)\\)");
  private double x, y, speed = 40;
  private boolean busy = false;

  @Override
  protected void setup() {
    Object[] args = getArguments();
    x = Double.parseDouble((String) args[0]);
    y = Double.parseDouble((String) args[1]);
    if (args.length > 2) speed = Double.parseDouble((String) args[2]);
    DFAgentDescription dfd = new DFAgentDescription();
    dfd.setName(getAID());
    ServiceDescription sd = new ServiceDescription();
    sd.setType("robot");
    sd.setName(getLocalName());
    sd.addProtocols(FIPANames.InteractionProtocol.FIPA_CONTRACT_NET);
    dfd.addServices(sd);
    try {
      DFService.register(this, dfd);
    } catch (FIPAException e) {
      e.printStackTrace();
    }
    MessageTemplate template =
        MessageTemplate.and(
            MessageTemplate.MatchProtocol(FIPANames.InteractionProtocol.FIPA_CONTRACT_NET),
            MessageTemplate.MatchPerformative(ACLMessage.CFP));
    addBehaviour(
        new ContractNetResponder(this, template) {
          @Override
          protected ACLMessage handleCfp(ACLMessage cfp) {
            ACLMessage reply = cfp.createReply();
            if (busy) {
              reply.setPerformative(ACLMessage.REFUSE);
              reply.setContent("((busy \"driving to a goal\"))");
              return reply;
            }
            StringBuilder costs = new StringBuilder("((costs (sequence");
            Matcher m = GOAL.matcher(cfp.getContent());
            while (m.find()) {
              double d = Math.hypot(Double.parseDouble(m.group(2)) - x,
                                    Double.parseDouble(m.group(3)) - y);
              costs.append(String.format(Locale.ROOT, " (cost :goal %s :value %.3f)",
                                         m.group(1), d));
            }
            costs.append(")))");
            reply.setPerformative(ACLMessage.PROPOSE);
            reply.setContent(costs.toString());
            return reply;
          }

          @Override
          protected ACLMessage handleAcceptProposal(ACLMessage cfp, ACLMessage propose,
                                                    ACLMessage accept) {
            ACLMessage reply = accept.createReply();
            Matcher m = GOAL.matcher(accept.getContent());
            if (!m.find()) {
              reply.setPerformative(ACLMessage.NOT_UNDERSTOOD);
              reply.setContent("((unknown-goal \"" + accept.getContent().replace("\"", "'") + "\"))");
              return reply;
            }
            double gx = Double.parseDouble(m.group(2)), gy = Double.parseDouble(m.group(3));
            busy = true;
            doWait((long) (1000 * Math.hypot(gx - x, gy - y) / speed));  // as it drives
            x = gx;
            y = gy;
            busy = false;
            reply.setPerformative(ACLMessage.INFORM);
            reply.setContent("((done (reach :goal " + m.group(0) + ")))");
            return reply;
          }
        });
  }
}
