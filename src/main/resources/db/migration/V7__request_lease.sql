-- Issue 25, item 4: one PostgreSQL database shared by robot processes. A robot claims an outstanding request with
-- a lease, its name and until when by the database's clock, and renews it while it serves; a lease not renewed runs
-- out and the request returns to the pool (kbh.server.store.RequestPool). A SQLite data folder, served by one
-- process, has the columns too and leaves them empty.
ALTER TABLE requests ADD COLUMN lease_robot TEXT;
ALTER TABLE requests ADD COLUMN lease_until ${timestamp};
CREATE INDEX requests_outstanding ON requests(id) WHERE state NOT IN ('completed', 'failed', 'cancelled');
CREATE INDEX requests_by_lease_robot ON requests(lease_robot) WHERE lease_robot IS NOT NULL;
