-- The Memory Manager's Long-Term Memory (issue 13): one experience (the
-- thesis's "case structure") for each service the robot carried out, with
-- its legs, hand-over attempts, brakes, cancellations and re-plans. Times
-- are simulated milliseconds of the shift (the run) that made them: they are
-- what the robot learns from. stored_on is the wall-clock date the record was
-- stored, used only to prune records older than the retention limit.

CREATE TABLE experiences (
    id            INTEGER PRIMARY KEY AUTOINCREMENT,
    shift         INTEGER NOT NULL,        -- which run of the robot on this memory, from 1
    request_id    INTEGER NOT NULL,
    service       TEXT NOT NULL,
    requested_by  TEXT NOT NULL,
    requested_for TEXT NOT NULL,
    outcome       TEXT NOT NULL,           -- completed, failed, cancelled, outstanding (the shift ended first)
    reason        TEXT,
    sim_start_ms  INTEGER NOT NULL,        -- when the request was accepted
    sim_end_ms    INTEGER NOT NULL,
    stored_on     TEXT NOT NULL            -- yyyy-mm-dd, wall clock, for retention only
);
CREATE INDEX experiences_stored_on ON experiences(stored_on);

CREATE TABLE experience_legs (
    experience_id INTEGER NOT NULL REFERENCES experiences(id) ON DELETE CASCADE,
    seq           INTEGER NOT NULL,
    from_place    TEXT,                    -- NULL when the robot set off from no named place
    to_place      TEXT NOT NULL,
    planned_m     REAL,                    -- the planned path's length; NULL when no path was found
    driven_m      REAL NOT NULL,
    sim_start_ms  INTEGER NOT NULL,
    sim_end_ms    INTEGER NOT NULL,
    outcome       TEXT NOT NULL,           -- arrived, blocked, unreachable, aborted
    counted       INTEGER NOT NULL DEFAULT 1 -- 0 for the copy of a leg another experience of the shift holds
                                           -- (an office visit serves several requests): learning counts it once
);
CREATE INDEX experience_legs_route ON experience_legs(from_place, to_place, outcome, counted);
CREATE INDEX experience_legs_start ON experience_legs(sim_start_ms);

CREATE TABLE experience_hand_overs (
    experience_id INTEGER NOT NULL REFERENCES experiences(id) ON DELETE CASCADE,
    seq           INTEGER NOT NULL,
    receiver      TEXT NOT NULL,
    present       INTEGER NOT NULL,        -- 1 present, 0 absent
    sim_ms        INTEGER NOT NULL,
    hour_of_day   INTEGER NOT NULL         -- of the simulated clock
);
CREATE INDEX experience_hand_overs_receiver ON experience_hand_overs(receiver);

CREATE TABLE experience_brakes (
    experience_id INTEGER NOT NULL REFERENCES experiences(id) ON DELETE CASCADE,
    sim_ms        INTEGER NOT NULL,
    reason        TEXT NOT NULL
);

CREATE TABLE experience_cancellations (
    experience_id INTEGER NOT NULL REFERENCES experiences(id) ON DELETE CASCADE,
    sim_ms        INTEGER NOT NULL,
    by_user       TEXT NOT NULL
);

CREATE TABLE experience_replans (
    experience_id INTEGER NOT NULL REFERENCES experiences(id) ON DELETE CASCADE,
    sim_ms        INTEGER NOT NULL,
    why           TEXT NOT NULL
);
