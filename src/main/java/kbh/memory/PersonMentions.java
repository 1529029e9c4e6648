package kbh.memory;

import java.sql.Connection;
import java.sql.SQLException;
import java.util.regex.Pattern;
import org.sqlite.Function;

/**
 * The SQL function {@code mentions(text, id)}: 1 when the text names the person id as a word. Forgetting a
 * person must erase every record that names them and nothing else: a plain {@code LIKE '%p0%'} would also
 * erase what is recorded about p01 ... p09.
 */
final class PersonMentions extends Function {
    private PersonMentions() {
    }

    /** Registers the function on one connection (SQLite functions live per connection). */
    static void register(Connection db) throws SQLException {
        Function.create(db, "mentions", new PersonMentions(), 2, Function.FLAG_DETERMINISTIC);
    }

    /** @return true when the text holds the id, not as a part of a longer id or word */
    static boolean names(String text, String id) {
        return text != null && !id.isEmpty() && Pattern.compile("(?<![\\p{L}\\p{N}_])" + Pattern.quote(id)
                + "(?![\\p{L}\\p{N}_])").matcher(text).find();
    }

    @Override
    protected void xFunc() throws SQLException {
        result(names(value_text(0), value_text(1)) ? 1 : 0);
    }
}
