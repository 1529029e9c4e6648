package kbh.cli;

import kbh.util.KbhHome;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/** The thesis's office test cases of section 5.2.4, bundled as object facts files. */
final class OfficeCases {
    static final List<String> NAMES = List.of("1a", "1b", "2", "3");

    private OfficeCases() {
    }

    /** @return the objects file of a case */
    static Path file(String name) {
        String n = name.toLowerCase(java.util.Locale.ROOT).replace("case", "").replace("-", "");
        if (!NAMES.contains(n)) {
            throw new IllegalArgumentException("unknown case '" + name + "': the thesis's office cases are "
                    + String.join(", ", NAMES));
        }
        Path p = KbhHome.get().resolve("src/main/prolog/cases/office_case" + n + ".P");
        if (!Files.isRegularFile(p)) {
            throw new IllegalArgumentException("the case file is missing: " + p);
        }
        return p;
    }
}
