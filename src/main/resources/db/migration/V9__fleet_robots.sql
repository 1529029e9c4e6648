-- Issue 25, item 4: the robots of a fleet whose processes share one PostgreSQL database, each as it last said
-- where its next work can begin and what it holds, so that the process that takes a request in asks the fleet
-- policy with every robot, as one process's fleet does. A SQLite data folder has the table and leaves it empty.
CREATE TABLE fleet_robots (
    name          TEXT PRIMARY KEY,
    stopped_why   TEXT,                  -- null while it takes requests
    start_place   TEXT,
    start_seconds ${float64} NOT NULL,   -- from seen_at until its next work can begin
    held          TEXT NOT NULL,         -- what it holds, in its plan's order: a line "id|by|end place|seconds" each
    seen_at       ${timestamp} NOT NULL  -- by the database's clock
);
