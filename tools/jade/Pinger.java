/*
 * Pinger - a small JADE agent that measures request/inform round trips to a
 * remote FIPA agent over the platform's message transport (e.g. the HTTP MTP).
 *
 * Usage (JADE agent arguments, comma separated on the jade.Boot command line):
 *
 *   pinger:Pinger(target-aid-name,target-url,count,inflight[,timeout-ms])
 *
 *   target-aid-name  full name (GUID) of the target agent, e.g. ping@jadeplat
 *   target-url       transport address of the target platform's ACC,
 *                    e.g. http://127.0.0.1:7778/acc
 *   count            number of REQUEST messages to send (content "ping")
 *   inflight         maximum number of requests outstanding at any time
 *   timeout-ms       optional; a request with no reply after this long counts
 *                    as failed (default 10000)
 *
 * Every request gets its own conversation-id (also used as reply-with), so a
 * reply is matched by conversation-id, or failing that by in-reply-to. The
 * round-trip time of each request is taken with System.nanoTime from just
 * before send() to the moment its reply is taken from the agent's queue. A
 * reply other than INFORM, and a request that times out, counts as failed.
 *
 * When every request is settled the agent prints one JSON line on stdout:
 *
 *   {"count":N,"p50_us":..,"p99_us":..,"msgs_per_s":..,"failed":F}
 *
 * where count is the number of requests sent, p50_us/p99_us are nearest-rank
 * percentiles of the successful round trips in microseconds, and msgs_per_s is
 * successful round trips per second of wall time (first send to last reply).
 * It then exits the JVM (and with it the whole platform): status 0 when no
 * request failed, 1 otherwise, 64 on bad arguments.
 *
 * The target AID is built with the given name and address only, so the
 * message leaves through the MTP even when the target lives on another
 * platform on the same host. Build against jade.jar:
 *
 *   javac -cp jade.jar -d classes Pinger.java
 */

import jade.core.AID;
import jade.core.Agent;
import jade.core.behaviours.SimpleBehaviour;
import jade.lang.acl.ACLMessage;

import java.util.Arrays;
import java.util.HashMap;
import java.util.Iterator;
import java.util.Map;

public class Pinger extends Agent {

    private static final long DEFAULT_TIMEOUT_MS = 10000;

    private AID target;
    private int count;
    private int inflight;
    private long timeoutNanos;

    @Override
    protected void setup() {
        Object[] args = getArguments();
        try {
            if (args == null || args.length < 4 || args.length > 5) {
                throw new IllegalArgumentException("expected 4 or 5 arguments");
            }
            target = new AID(args[0].toString().trim(), AID.ISGUID);
            target.addAddresses(args[1].toString().trim());
            count = Integer.parseInt(args[2].toString().trim());
            inflight = Integer.parseInt(args[3].toString().trim());
            long timeoutMs = args.length == 5
                    ? Long.parseLong(args[4].toString().trim()) : DEFAULT_TIMEOUT_MS;
            if (count < 1 || inflight < 1 || timeoutMs < 1) {
                throw new IllegalArgumentException("count, inflight and timeout-ms must be positive");
            }
            timeoutNanos = timeoutMs * 1000000L;
        } catch (RuntimeException e) {
            System.err.println("Pinger: " + e.getMessage());
            System.err.println("usage: Pinger(target-aid-name,target-url,count,inflight[,timeout-ms])");
            System.exit(64);
            return;
        }
        addBehaviour(new PingLoop());
    }

    /** Keeps up to {@code inflight} requests outstanding until all {@code count} are settled. */
    private class PingLoop extends SimpleBehaviour {

        private final String prefix = getLocalName() + "-" + System.currentTimeMillis() + "-";
        /** conversation-id -> send time (System.nanoTime) of the outstanding requests. */
        private final Map<String, Long> outstanding = new HashMap<String, Long>();
        private final long[] rtts = new long[count];
        private int sent;
        private int succeeded;
        private int failed;
        private long startNanos;
        private long lastReplyNanos;
        private boolean done;

        @Override
        public void action() {
            if (sent == 0) {
                startNanos = System.nanoTime();
            }
            while (sent < count && outstanding.size() < inflight) {
                sendPing();
            }

            ACLMessage reply;
            while ((reply = receive()) != null) {
                handle(reply, System.nanoTime());
            }

            long now = System.nanoTime();
            long nextDeadline = Long.MAX_VALUE;
            for (Iterator<Long> it = outstanding.values().iterator(); it.hasNext(); ) {
                long deadline = it.next() + timeoutNanos;
                if (deadline <= now) {
                    it.remove();
                    failed++;
                } else {
                    nextDeadline = Math.min(nextDeadline, deadline);
                }
            }

            if (sent == count && outstanding.isEmpty()) {
                finish();
            } else if (outstanding.size() == inflight || sent == count) {
                // Wait for a reply or for the earliest deadline.
                block(Math.max(1, (nextDeadline - now) / 1000000L));
            }
            // Otherwise a slot was freed: run again at once to fill the window.
        }

        private void sendPing() {
            String id = prefix + sent;
            ACLMessage req = new ACLMessage(ACLMessage.REQUEST);
            req.addReceiver(target);
            req.setContent("ping");
            req.setConversationId(id);
            req.setReplyWith(id);
            outstanding.put(id, System.nanoTime());
            sent++;
            send(req);
        }

        private void handle(ACLMessage reply, long now) {
            String id = reply.getConversationId();
            Long sentAt = id == null ? null : outstanding.remove(id);
            if (sentAt == null && reply.getInReplyTo() != null) {
                sentAt = outstanding.remove(reply.getInReplyTo());
            }
            if (sentAt == null) {
                // Late reply to a timed-out request, or a stray message (e.g. an
                // AMS failure without our ids): ignore it.
                if (reply.getPerformative() == ACLMessage.FAILURE) {
                    System.err.println("Pinger: unmatched FAILURE: " + reply.getContent());
                }
                return;
            }
            if (reply.getPerformative() == ACLMessage.INFORM) {
                rtts[succeeded++] = now - sentAt;
                lastReplyNanos = now;
            } else {
                failed++;
                System.err.println("Pinger: " + ACLMessage.getPerformative(reply.getPerformative())
                        + " for " + id + ": " + reply.getContent());
            }
        }

        private void finish() {
            done = true;
            long[] ok = Arrays.copyOf(rtts, succeeded);
            Arrays.sort(ok);
            double seconds = (lastReplyNanos - startNanos) / 1e9;
            double rate = succeeded > 0 && seconds > 0 ? succeeded / seconds : 0.0;
            System.out.println(String.format(java.util.Locale.ROOT,
                    "{\"count\":%d,\"p50_us\":%d,\"p99_us\":%d,\"msgs_per_s\":%.1f,\"failed\":%d}",
                    sent, percentileMicros(ok, 0.50), percentileMicros(ok, 0.99), rate, failed));
            System.out.flush();
            System.exit(failed == 0 ? 0 : 1);
        }

        @Override
        public boolean done() {
            return done;
        }
    }

    /** Nearest-rank percentile of sorted nanosecond samples, in microseconds (0 if none). */
    private static long percentileMicros(long[] sorted, double q) {
        if (sorted.length == 0) {
            return 0;
        }
        int rank = (int) Math.ceil(q * sorted.length);
        return sorted[Math.max(0, rank - 1)] / 1000L;
    }
}
