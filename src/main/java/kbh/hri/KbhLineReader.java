package kbh.hri;

import java.util.Map;
import org.jline.reader.impl.LineReaderImpl;
import org.jline.reader.impl.SimpleMaskingCallback;
import org.jline.terminal.Terminal;
import org.jline.utils.AttributedString;

/**
 * JLine's line reader with the two things the HRI Panel needs on top: the
 * status line is the first row of the prompt, redrawn under the reader's own
 * lock, and the line being read can be turned into a masked one (a secret
 * asked while the next command was already being read). Everything the
 * console writes goes through {@link #printAbove}, which takes the same lock,
 * so the screen has one writer.
 */
final class KbhLineReader extends LineReaderImpl {
    /** The prompt's last row: what stays on screen in front of an accepted line. */
    private volatile String inputPrompt = "kbh> ";
    /** True while the line being read is a secret. */
    private boolean secret;

    KbhLineReader(Terminal terminal, Map<String, Object> variables) {
        super(terminal, "kbh", variables);
    }

    /** @return the prompt text for a read: the status row (if any) above the input prompt */
    static String promptText(String status, String input) {
        return status.isEmpty() ? input : status + "\n" + input;
    }

    /**
     * Shows a new status row above the line being typed, keeping what is typed and where the cursor is.
     * Nothing is drawn while no line is read: the next read's prompt carries the status.
     */
    void showStatus(String status) {
        lock.lock();
        try {
            if (reading && !secret) {
                prompt = new AttributedString(promptText(status, inputPrompt));
                redisplay();
            }
        } finally {
            lock.unlock();
        }
    }

    /**
     * Turns the line being read into a masked one with this prompt; what was typed ahead is cleared,
     * since it was typed as a command, not as a secret.
     *
     * @return false when no line is being read (the caller tries again when the next read has begun)
     */
    boolean maskCurrentRead(String secretPrompt) {
        lock.lock();
        try {
            if (!reading) {
                return false;
            }
            if (!secret) {
                secret = true;
                inputPrompt = secretPrompt;
                maskingCallback = new SimpleMaskingCallback('*');
                buf.clear();
                prompt = new AttributedString(secretPrompt);
                redisplay();
            }
            return true;
        } finally {
            lock.unlock();
        }
    }

    /** Marks the next read as a secret one or a command one, before it begins. */
    void beginRead(String input, boolean isSecret) {
        lock.lock();
        try {
            inputPrompt = input;
            secret = isSecret;
        } finally {
            lock.unlock();
        }
    }

    /** @return whether the read that just ended was a secret one */
    boolean readWasSecret() {
        lock.lock();
        try {
            return secret;
        } finally {
            lock.unlock();
        }
    }

    /** Clears the prompt and the typed text from the screen, for the console's last words. */
    void clearInput() {
        lock.lock();
        try {
            if (reading) {
                buf.clear();
                prompt = new AttributedString("");
                redisplay();
            }
        } finally {
            lock.unlock();
        }
    }

    /**
     * A line that ends (accepted, Ctrl-C, Ctrl-D) stays on screen behind the bare input prompt, not behind a
     * status row that would be stale in the scroll-back.
     */
    @Override
    protected void cleanup() {
        prompt = new AttributedString(inputPrompt);
        super.cleanup();
    }
}
