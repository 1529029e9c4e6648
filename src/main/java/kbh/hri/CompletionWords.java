package kbh.hri;

import java.util.List;

/** What the HRI Panel's tab completion may offer after a command word, by argument position. */
public interface CompletionWords {
    /**
     * @param command the canonical command name (e.g. "request"), or null for the first word
     * @param argIndex 0 for the first argument after the command
     * @return the candidate words
     */
    List<String> candidates(String command, int argIndex);
}
