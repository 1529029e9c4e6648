-- Issue 25, item 4: any process serves the panels of the whole fleet. With its report, each robot's process writes
-- what a panel shows of the robot (its pose, state, route, what it does: JSON), and it carries out the brakes and
-- releases that a panel of another process asked of it, writing its answer. A SQLite data folder, served by one
-- process, has them too and leaves them empty.
ALTER TABLE fleet_robots ADD COLUMN view TEXT;
CREATE TABLE fleet_commands (
    seq      ${serial},
    robot    TEXT NOT NULL,          -- the robot asked
    command  TEXT NOT NULL,          -- brake or release
    user_id  TEXT NOT NULL,          -- who asked, at another process's panel
    asked_at ${timestamp} NOT NULL,  -- by the database's clock
    answer   TEXT                    -- the robot's process's reply; null until it has acted
);
CREATE INDEX fleet_commands_unanswered ON fleet_commands(robot) WHERE answer IS NULL;
