package kbh.supervisor;

import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * A thread of the Executive Supervisor that owns its work: other threads
 * post items to its inbox and it handles them one at a time, in order.
 * A failing item is logged and the thread goes on with the next one.
 *
 * @param <T> what is posted
 */
abstract class InboxThread<T> extends Thread {
    private static final Logger LOG = LoggerFactory.getLogger(InboxThread.class);

    private final BlockingQueue<T> inbox = new LinkedBlockingQueue<>();
    private volatile boolean stopping;

    InboxThread(String name) {
        super(name);
        setDaemon(true);
    }

    /** Queues an item for this thread; any thread may call it. After shut-down the item is abandoned at once. */
    final void post(T item) {
        inbox.add(item);
        if (stopping) {
            abandonQueued();
        }
    }

    /** Stops after the item being handled; what is still queued is abandoned, so that no caller waits for ever. */
    void shutdown() {
        stopping = true;
        interrupt();
        abandonQueued();
    }

    private void abandonQueued() {
        for (T item = inbox.poll(); item != null; item = inbox.poll()) {
            abandon(item);
        }
    }

    /** Tells whoever waits on an item that it will not be handled (the supervisor shut down). */
    protected abstract void abandon(T item);

    /** Handles one item, on this thread. */
    protected abstract void handle(T item);

    @Override
    public final void run() {
        while (!stopping) {
            T item;
            try {
                item = inbox.take();
            } catch (InterruptedException e) {
                return;
            }
            try {
                handle(item);
            } catch (RuntimeException e) {
                LOG.error("{} failed: {}", getName(), kbh.util.Failures.describe(e));
                LOG.debug("{} failed on {}", getName(), item, e);
            }
        }
    }
}
