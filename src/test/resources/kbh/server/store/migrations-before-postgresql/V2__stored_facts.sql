-- The person/user/room facts of the Policy-Base that the server keeps
-- (access_policy:stored_facts/3): imported from the Policy-Base folder at
-- the first start, edited through the API, put in place of the folder's
-- facts at every start.
CREATE TABLE facts (
    kind     TEXT NOT NULL,    -- module:name/arity, e.g. user_facts:user/5
    key      TEXT NOT NULL,    -- the fact's first argument
    text     TEXT NOT NULL,    -- the fact as Prolog reads it back
    position INTEGER NOT NULL, -- the order of the facts, as in the folder
    PRIMARY KEY (kind, key)
);
