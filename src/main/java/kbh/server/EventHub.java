package kbh.server;

import com.fasterxml.jackson.core.JsonProcessingException;
import io.javalin.http.sse.SseClient;
import java.util.List;
import java.util.Map;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.function.BiPredicate;
import java.util.function.Predicate;
import kbh.server.auth.Accounts;
import kbh.util.Timeline;

/**
 * The event stream: every timeline event, as JSON, to every connected panel
 * whose user may see it (Server-Sent Events). One thread decides who gets
 * what and never writes to a socket: each panel has its own bounded queue and
 * its own writer ({@link Outbox}), so a panel that does not read loses only
 * its own events, and is told so, while the others get theirs (issue 27, row 3).
 */
public final class EventHub implements AutoCloseable {
    /** A panel: its stream, its user, whether it takes poses, and what is still to be written to it. */
    private record Client(SseClient sse, Accounts.Session session, boolean poses, Outbox outbox) {
    }

    /** The robot's pose, sent as SSE event "pose" to the panels that asked for it (the web panel's map). */
    private record Pose(Map<String, Object> json) {
    }

    /** How often the pose goes out, in real time: the map moves 10 times a second. */
    static final long POSE_EVERY_MS = 100;

    /** An event and its place in this run's timeline (the SSE id a client may resume from). */
    private record Numbered(long seq, Timeline.Event event) {
    }

    /** A panel to add, with the event it has seen last (0: none of the past, -1: none at all). */
    private record Join(Client client, long since) {
    }

    private static final Numbered STOP = new Numbered(-1, null);
    /** Asks the sender thread to end the streams whose sessions have ended. */
    private static final Object CHECK_SESSIONS = new Object();
    /**
     * How often the streams' sessions are checked, in real time: a stream ends within this of its session
     * (log-out, a new secret, a removed account, expiry; also by kbh users on the command line).
     */
    static final long SESSION_CHECK_MS = 500;

    private final Timeline timeline;
    private final BiPredicate<Accounts.Session, Timeline.Event> mayShow;
    private final Predicate<Accounts.Session> live;
    private final List<Client> clients = new CopyOnWriteArrayList<>();
    /** Events and joins, in order: a panel joins between two events, so it misses none and gets none twice. */
    private final BlockingQueue<Object> queue = new LinkedBlockingQueue<>();
    /** The last event sent (sender thread only). */
    private long sent;
    private final Thread sender;
    private final java.util.concurrent.ScheduledExecutorService poses;

    /**
     * @param pose the robot's pose now, as the "pose" event's JSON (called on a timer thread)
     * @param live whether a session still holds (checked every {@link #SESSION_CHECK_MS})
     */
    EventHub(Timeline timeline, BiPredicate<Accounts.Session, Timeline.Event> mayShow,
            java.util.function.Supplier<Map<String, Object>> pose, Predicate<Accounts.Session> live) {
        this.timeline = timeline;
        this.mayShow = mayShow;
        this.live = live;
        this.poses = java.util.concurrent.Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "event-stream-pose");
            t.setDaemon(true);
            return t;
        });
        poses.scheduleAtFixedRate(() -> {
            if (clients.stream().anyMatch(Client::poses)) {
                queue.add(new Pose(pose.get()));
            }
        }, POSE_EVERY_MS, POSE_EVERY_MS, java.util.concurrent.TimeUnit.MILLISECONDS);
        poses.scheduleAtFixedRate(() -> {
            if (!clients.isEmpty()) {
                queue.add(CHECK_SESSIONS);
            }
        }, SESSION_CHECK_MS, SESSION_CHECK_MS, java.util.concurrent.TimeUnit.MILLISECONDS);
        long[] seq = {0};
        timeline.onEvent(e -> queue.add(new Numbered(++seq[0], e)));
        this.sender = new Thread(this::send, "event-stream");
        sender.setDaemon(true);
        sender.start();
    }

    /**
     * A panel connects: it gets the events it may see from after {@code since} (0: none of the past, -1: all of
     * this run), then each new one.
     */
    void connect(SseClient sse, Accounts.Session session, long since, boolean withPoses) {
        sse.keepAlive();
        Client c = new Client(sse, session, withPoses, new Outbox(sse, session.user()));
        sse.onClose(() -> gone(c));
        queue.add(new Join(c, since));
    }

    private void gone(Client c) {
        clients.remove(c);
        c.outbox().close();
    }

    /**
     * Sender thread: the past events the panel asked for, up to the last one sent, then the panel joins. The past
     * is read from the timeline by the panel's own writer, so that a long one does not fill its queue.
     */
    private void join(Join j) {
        Client c = j.client();
        long from = j.since() < 0 ? 0 : Math.min(j.since(), sent);
        long to = j.since() == 0 ? from : sent;
        c.outbox().start(() -> {
            List<Timeline.Event> past = timeline.events(); // event n is past[n - 1]
            for (long n = from + 1; n <= Math.min(to, past.size()); n++) {
                Outbox.Frame f = frame(c, new Numbered(n, past.get((int) n - 1)));
                if (f != null) {
                    c.outbox().write(f);
                }
            }
            c.sse().sendComment("connected as " + c.session().user());
        });
        clients.add(c);
    }

    private void send() {
        try {
            while (true) {
                Object next = queue.take();
                if (next == STOP) {
                    return;
                }
                if (next instanceof Join j) {
                    join(j);
                    continue;
                }
                if (next instanceof Pose p) {
                    sendPose(p);
                    continue;
                }
                if (next == CHECK_SESSIONS) {
                    endStreamsOfEndedSessions();
                    continue;
                }
                Numbered n = (Numbered) next;
                sent = n.seq();
                for (Client c : clients) {
                    deliver(c, n);
                }
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** Sender thread: a stream whose session has ended says so and closes (a panel's EventSource then gets 401). */
    private void endStreamsOfEndedSessions() {
        for (Client c : clients) {
            if (!live.test(c.session())) {
                clients.remove(c);
                try {
                    c.sse().sendComment("the session has ended: log in again");
                } catch (RuntimeException e) {
                    // gone away already
                }
                c.sse().close();
            }
        }
    }

    private void sendPose(Pose p) {
        String data;
        try {
            data = ApiJson.MAPPER.writeValueAsString(p.json());
        } catch (JsonProcessingException e) {
            return;
        }
        Outbox.Frame f = new Outbox.Frame("pose", data, null);
        for (Client c : clients) {
            if (c.poses() && !c.sse().terminated()) {
                c.outbox().offerPose(f); // a pose missed is replaced by the next one a tenth of a second later
            }
        }
    }

    private void deliver(Client c, Numbered n) {
        if (c.sse().terminated()) {
            gone(c);
            return;
        }
        Outbox.Frame f = frame(c, n);
        if (f != null) {
            c.outbox().offer(f);
        }
    }

    /**
     * @return the event as the client may see it; for one it may not see, a "changed" frame without its content (a
     *     plan about another person's request may schedule this person's too: the panel, which does not poll, reads
     *     its lists again); null when the decision failed (that client loses this event, the others do not)
     */
    private Outbox.Frame frame(Client c, Numbered n) {
        try {
            if (mayShow.test(c.session(), n.event())) {
                return new Outbox.Frame("event", ApiJson.MAPPER.writeValueAsString(n.event()), String.valueOf(n.seq()));
            }
            return new Outbox.Frame("changed", "{}", String.valueOf(n.seq()));
        } catch (JsonProcessingException | RuntimeException e) {
            return null;
        }
    }

    @Override
    public void close() {
        poses.shutdownNow();
        queue.add(STOP);
        for (Client c : clients) {
            c.outbox().close();
            c.sse().close();
        }
    }
}
