package kbh.service;

import java.util.List;
import kbh.planner.office.DeliveryObject;

/**
 * What an office delivery round achieved, for the report to the secretary.
 *
 * @param report one line per object: delivered, not delivered (why), or re-scheduled
 * @param rescheduled objects to deliver on the next round (the round was aborted before them)
 */
public record MissionResult(List<String> report, List<DeliveryObject> rescheduled) {
}
