-- The journal of kbh serve (issue 9): users, every request with each of its
-- state changes, the timeline's events, and the audit log. A request row is
-- committed before its 201 is sent; the server replays the outstanding ones
-- after a restart.

CREATE TABLE users (
    id            TEXT PRIMARY KEY,
    secret_hash   TEXT NOT NULL,          -- bcrypt, never the secret
    created_at    TEXT NOT NULL,
    failed_logins INTEGER NOT NULL DEFAULT 0,
    locked_until  ${int64} NOT NULL DEFAULT 0 -- epoch millis; 0 = not locked
);

CREATE TABLE requests (
    id                 ${int64} PRIMARY KEY,
    service            TEXT NOT NULL,
    requested_by       TEXT NOT NULL,
    requested_for      TEXT NOT NULL,
    from_place         TEXT,
    to_place           TEXT,
    item_category      TEXT,
    item_confidential  INTEGER,
    item_urgent        INTEGER,
    state              TEXT NOT NULL,      -- accepted, scheduled, in_service, completed, failed, cancelled
    reason             TEXT,
    accepted_at        TEXT NOT NULL,
    updated_at         TEXT NOT NULL
);

CREATE TABLE request_states (
    seq        ${serial},
    request_id ${int64} NOT NULL REFERENCES requests(id),
    state      TEXT NOT NULL,
    reason     TEXT,
    run        INTEGER NOT NULL,
    sim_ms     ${int64} NOT NULL,
    at         TEXT NOT NULL
);

CREATE TABLE events (
    seq        ${serial},
    run        INTEGER NOT NULL,           -- which start of the server; simulated time restarts each run
    sim_ms     ${int64} NOT NULL,
    kind       TEXT NOT NULL,
    request_id ${int64},
    text       TEXT NOT NULL
);

CREATE TABLE audit (
    seq     ${serial},
    at      TEXT NOT NULL,
    user_id TEXT,
    action  TEXT NOT NULL,
    outcome TEXT NOT NULL,                 -- allowed, refused, failed
    rule    TEXT,
    detail  TEXT
);

CREATE TABLE runs (
    run        ${serial},
    started_at TEXT NOT NULL,
    setting    TEXT NOT NULL,
    world      TEXT NOT NULL
);

CREATE TABLE settings (
    key   TEXT PRIMARY KEY,
    value TEXT NOT NULL
);
