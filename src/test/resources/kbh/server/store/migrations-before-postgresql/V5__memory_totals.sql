-- Kept aggregates of the Long-Term Memory (issue 28): what recall before
-- planning reads, kept up to date as each experience is archived (in the
-- same transaction) and rebuilt when experiences are erased, so that recall
-- reads a few rows instead of every experience stored.

CREATE TABLE leg_totals (
    from_place TEXT NOT NULL,
    to_place   TEXT NOT NULL,
    total_ms   INTEGER NOT NULL,           -- the summed durations of the counted legs the robot arrived at
    legs       INTEGER NOT NULL,
    PRIMARY KEY (from_place, to_place)
);

CREATE TABLE absence_totals (
    receiver    TEXT NOT NULL,
    hour_of_day INTEGER NOT NULL,
    absent      INTEGER NOT NULL,          -- hand-over attempts that found the receiver absent
    attempts    INTEGER NOT NULL,
    PRIMARY KEY (receiver, hour_of_day)
);

CREATE TABLE recent_hand_overs (           -- each receiver's last 10 hand-over attempts
    receiver      TEXT NOT NULL,
    shift         INTEGER NOT NULL,
    sim_ms        INTEGER NOT NULL,
    experience_id INTEGER NOT NULL,
    seq           INTEGER NOT NULL,
    present       INTEGER NOT NULL
);
CREATE INDEX recent_hand_overs_receiver ON recent_hand_overs(receiver);

INSERT INTO leg_totals SELECT from_place, to_place, SUM(sim_end_ms - sim_start_ms), COUNT(*) FROM experience_legs
    WHERE outcome = 'arrived' AND counted = 1 AND from_place IS NOT NULL GROUP BY from_place, to_place;
INSERT INTO absence_totals SELECT receiver, hour_of_day, SUM(1 - present), COUNT(*) FROM experience_hand_overs
    GROUP BY receiver, hour_of_day;
INSERT INTO recent_hand_overs SELECT receiver, shift, sim_ms, experience_id, seq, present FROM (SELECT h.receiver,
    e.shift, h.sim_ms, h.experience_id, h.seq, h.present, ROW_NUMBER() OVER (PARTITION BY h.receiver ORDER BY
    e.shift DESC, h.sim_ms DESC, e.id DESC, h.seq DESC) AS ago FROM experience_hand_overs h JOIN experiences e
    ON e.id = h.experience_id) WHERE ago <= 10;
