package kbh.hri;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import kbh.planner.FormLayout;

/**
 * A console's request line, read by the setting's form (the setting contract's form/1): the fields in order, then
 * the flags, each alone or followed by yes or no (the thesis's office panel asks "confidential? yes/no"). The
 * robot's own console and one connected to a server read a line with this one reader, so a line with a field
 * missing gets the same sentence from both; what the words mean (a service word, a mistyped id) is the door's.
 */
final class RequestLine {
    /** The words a form's fields take, as the console knows them. */
    interface Words {
        /** @return the services the user may name: the word people type (console word, else name) to the service */
        Map<String, String> services();

        /** @return the people's ids */
        List<String> people();

        /** @return the ids of people but the requesters (the office's receivers) */
        List<String> receivers();

        /** @return the places' names */
        List<String> places();
    }

    /**
     * A line read: each slot's word as typed, the flags set.
     *
     * @param slots slot to word: service, for, from, to, category, as the form has them (and its fixed slots)
     * @param flags the flags set, each to true or false
     */
    record Filled(Map<String, String> slots, Map<String, Boolean> flags) {
        /** @return whether the line set a flag */
        boolean flag(String slot) {
            return flags.getOrDefault(slot, false);
        }

        /**
         * @return the request form of the words as typed, for the door: it reads a service's word, a person's name
         *     and a place's number, and gives a mistyped one its "did you mean", for every front-end alike
         */
        kbh.supervisor.RequestForm form(String user) {
            kbh.supervisor.Request.Item item = slots.containsKey("category") ? new kbh.supervisor.Request.Item(
                    slots.get("category"), flag("confidential"), flag("urgent")) : null;
            return new kbh.supervisor.RequestForm(0, user, slots.get("service"), slots.get("for"), slots.get("from"),
                    slots.get("to"), item);
        }
    }

    /** The line read, or the sentence that says what is wrong with it. */
    record Read(Filled filled, String error) {
    }

    /**
     * @return the request line of a robot's own console: its words from the supervisor's setting and door, for
     *     whoever is logged in when it is read
     */
    static RequestLine of(kbh.supervisor.ExecutiveSupervisor es, java.util.function.Supplier<String> user) {
        return new RequestLine(es.setting().form(), new Words() {
            @Override
            public Map<String, String> services() {
                Map<String, String> words = new LinkedHashMap<>();
                for (String s : es.door().offered(user.get(), es.setting().services())) {
                    String w = es.setting().consoleWord(s);
                    words.put(w == null ? s : w, s);
                }
                return words;
            }

            @Override
            public List<String> people() {
                return new ArrayList<>(es.setting().people().keySet());
            }

            @Override
            public List<String> receivers() {
                List<String> requesters = es.setting().requesters();
                return people().stream().filter(id -> !requesters.contains(id)).toList();
            }

            @Override
            public List<String> places() {
                return es.world().places().stream().map(kbh.world.Place::name).toList();
            }
        });
    }

    private final FormLayout form;
    private final Words words;

    RequestLine(FormLayout form, Words words) {
        this.form = form;
        this.words = words;
    }

    /** @return how a request is typed: "request SERVICE FOR FROM TO" */
    String usage() {
        return form.usage();
    }

    /**
     * @param user who is logged in, or null: an example serves them where it names a person
     * @return an example line, from the first words each field takes
     */
    String example(String user) {
        List<String> line = new ArrayList<>(List.of("request"));
        List<String> places = words.places();
        int place = 0;
        for (FormLayout.Field f : form.fields()) {
            List<String> taken = choices(f);
            if (f.values().equals("places")) {
                taken = places.isEmpty() ? taken : List.of(places.get(Math.min(place++, places.size() - 1)));
            } else if (user != null && taken.contains(user)) {
                taken = List.of(user);
            }
            line.add(taken.isEmpty() ? f.word() : quoted(taken.get(0)));
        }
        if (!form.flags().isEmpty()) {
            line.add(form.flags().get(form.flags().size() - 1).slot());
        }
        return String.join(" ", line);
    }

    /** @return the lines of help request: each field, then the flags */
    List<String> help(String user) {
        List<String> out = new ArrayList<>();
        for (FormLayout.Field f : form.fields()) {
            String listed = switch (f.values()) {
                case "services" -> {
                    List<String> named = new ArrayList<>();
                    words.services().forEach((w, s) -> named.add(w.equals(s) ? s : w + " (" + s + ")"));
                    yield ": " + String.join(", ", named);
                }
                case "choices" -> ": " + String.join(", ", f.choices());
                default -> "";
            };
            out.add(f.word() + ": " + f.help() + listed);
        }
        List<String> after = new ArrayList<>();
        form.flags().forEach(f -> after.add(f.slot() + " (" + f.help() + ")"));
        form.plain().forEach(p -> after.add(p.word() + " (" + p.help() + ")"));
        if (!after.isEmpty()) {
            out.add("then any of " + String.join(", ", after)
                    + (form.flags().isEmpty() ? "" : "; " + either(flagSlots()) + " may be followed by yes or no"));
        }
        out.add("e.g. " + example(user));
        return out;
    }

    /** @return what may be typed as word argIndex of a request, for completion */
    List<String> candidates(int argIndex) {
        if (argIndex < form.fields().size()) {
            return choices(form.fields().get(argIndex));
        }
        return trailing();
    }

    private List<String> flagSlots() {
        return form.flags().stream().map(FormLayout.Flag::slot).toList();
    }

    /** @return the words that may follow the fields: the flags, then the plain words */
    private List<String> trailing() {
        List<String> words = new ArrayList<>(flagSlots());
        form.plain().forEach(p -> words.add(p.word()));
        return words;
    }

    private List<String> choices(FormLayout.Field f) {
        return switch (f.values()) {
            case "services" -> new ArrayList<>(words.services().keySet());
            case "people" -> words.people();
            case "receivers" -> words.receivers();
            case "places" -> words.places();
            default -> f.choices();
        };
    }

    /**
     * @param line the words after "request"
     * @param user who is logged in, for the example in a sentence
     */
    Read read(List<String> line, String user) {
        List<FormLayout.Field> fields = form.fields();
        if (line.size() < fields.size()) {
            return error("the request has no " + fields.get(line.size()).word() + ": say " + usage() + ", e.g. "
                    + example(user));
        }
        Map<String, String> slots = new LinkedHashMap<>(form.fixed());
        for (int i = 0; i < fields.size(); i++) {
            slots.put(fields.get(i).slot(), line.get(i));
        }
        List<String> rest = line.subList(fields.size(), line.size());
        if (!rest.isEmpty() && trailing().isEmpty()) {
            return error("the request has " + line.size() + " fields, not " + fields.size() + " ('" + rest.get(0)
                    + "' is extra): say " + usage() + "; put a name with spaces in quotes");
        }
        Map<String, Boolean> flags = new LinkedHashMap<>();
        for (int i = 0; i < rest.size(); i++) {
            String flag = named(rest.get(i));
            if (flag == null) {
                return error("unknown word '" + rest.get(i) + "' after the " + fields.get(fields.size() - 1).word()
                        + ": say " + either(trailing()) + (form.flags().isEmpty() ? ""
                        : " (" + either(flagSlots()) + " may be followed by yes or no)") + ", e.g. " + example(user));
            }
            Boolean answer = i + 1 < rest.size() ? yesNo(rest.get(i + 1)) : null;
            if (answer != null) {
                i++;
            }
            if (flagSlots().contains(flag)) {
                flags.put(flag, answer == null || answer);
            } // a plain word says the object is neither, with or without a yes
        }
        return new Read(new Filled(slots, flags), null);
    }

    /** @return the flag or plain word a word names: it or the start of it ("conf", "u"), in any case; else null */
    private String named(String word) {
        String w = word.toLowerCase(Locale.ROOT);
        List<String> meant = trailing().stream().filter(f -> f.startsWith(w)).toList();
        return meant.size() == 1 && !w.isEmpty() ? meant.get(0) : null;
    }

    /**
     * @return an accepted request as the person reads it at every console, e.g. "guidePatient for p03 from
     *     doctorsRoom to vipCabin", "Mail for kim, confidential, not urgent"
     */
    static String accepted(kbh.supervisor.Request r) {
        kbh.supervisor.Request.Item item = r.item();
        if (item == null) {
            return r.service() + " for " + r.requestedFor() + " from " + r.from() + " to " + r.to();
        }
        return item.category() + " for " + r.requestedFor() + ", " + (item.confidential() ? "" : "not ")
                + "confidential, " + (item.urgent() ? "" : "not ") + "urgent";
    }

    /**
     * @param rounds whether the setting plans rounds (its robot goes out when started, and comes back)
     * @param started whether the service was started already
     * @return what a person says next after a request was accepted, at every console: "" when the robot serves
     *     it without being told
     */
    static String next(boolean rounds, boolean started) {
        if (rounds) {
            return "; say schedule to see the plan, start to send the robot out";
        }
        return started ? "" : "; say schedule to see the plan, start to begin";
    }

    private static Boolean yesNo(String w) {
        return switch (w.toLowerCase(Locale.ROOT)) {
            case "yes", "y", "1", "true" -> Boolean.TRUE;
            case "no", "n", "0", "false" -> Boolean.FALSE;
            default -> null;
        };
    }

    /** @return "a, b or c" */
    private static String either(List<String> words) {
        if (words.size() < 2) {
            return String.join("", words);
        }
        return String.join(", ", words.subList(0, words.size() - 1)) + " or " + words.get(words.size() - 1);
    }

    private static String quoted(String word) {
        return word.contains(" ") ? "\"" + word + "\"" : word;
    }

    private static Read error(String sentence) {
        return new Read(null, sentence);
    }
}
