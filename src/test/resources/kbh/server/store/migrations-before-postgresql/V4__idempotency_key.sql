-- Issue 27, row 15: a client's Idempotency-Key travels with its request, so that a retry after a lost answer
-- (or a crash) gets the request it made instead of a second one. The key is the client's, per user; the hash is
-- of the request's body, so that the same key with another body is told apart.
ALTER TABLE requests ADD COLUMN idempotency_key TEXT;
ALTER TABLE requests ADD COLUMN idempotency_hash TEXT;
CREATE UNIQUE INDEX requests_by_idempotency_key ON requests(requested_by, idempotency_key)
    WHERE idempotency_key IS NOT NULL;
