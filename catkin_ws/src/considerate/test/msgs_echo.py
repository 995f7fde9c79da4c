#!/usr/bin/python3
"""Python side of test/msgs_exchange.test (Debian's rospy): echoes every considerate_msgs
message type back to the Rust test node with a known change, and serves the three
task-buffer services over an in-memory buffer."""
import rospy
from considerate_msgs.msg import Human, Instruction, PlannerStatus
from considerate_msgs.srv import (AddInstruction, AddInstructionResponse, CancelInstruction,
                                  CancelInstructionResponse, ListInstructions,
                                  ListInstructionsResponse)

FINISHED = (Instruction.DONE, Instruction.REJECTED, Instruction.CANCELLED)


def main():
    rospy.init_node("msgs_echo")
    pubs = {name: rospy.Publisher("/exchange/python/" + name, cls, queue_size=10)
            for name, cls in (("instruction", Instruction), ("human", Human),
                              ("planner_status", PlannerStatus))}

    def on_instruction(m):
        m.state = Instruction.DONE
        m.completed_at = m.start_time + 10.0
        m.reward = m.gamma * m.beta ** (m.completed_at - m.start_time)  # Eq. (4-2)
        m.reason = "python saw: " + m.reason
        pubs["instruction"].publish(m)

    def on_human(m):
        m.age += 1
        m.shirt_color = bytes(reversed(bytes(m.shirt_color)))
        m.schedules = list(m.schedules) + ["seen by python"]
        pubs["human"].publish(m)

    def on_status(m):
        m.done = list(m.done) + [99]
        m.accumulated_reward *= 2.0
        m.last_error = "python: ok"
        pubs["planner_status"].publish(m)

    rospy.Subscriber("/exchange/rust/instruction", Instruction, on_instruction)
    rospy.Subscriber("/exchange/rust/human", Human, on_human)
    rospy.Subscriber("/exchange/rust/planner_status", PlannerStatus, on_status)

    buffer = []  # instructions in arrival order

    def add(req):
        i = req.instruction
        if not i.gamma > 0:
            return AddInstructionResponse(False, "gamma must be > 0, got %g" % i.gamma, i.id)
        if not 0 < i.beta < 1:
            return AddInstructionResponse(False, "beta must lie in (0, 1), got %g" % i.beta, i.id)
        if any(b.id == i.id for b in buffer):
            return AddInstructionResponse(False, "duplicate id %d" % i.id, i.id)
        i.state = Instruction.PENDING
        buffer.append(i)
        return AddInstructionResponse(True, "", i.id)

    def cancel(req):
        for b in buffer:
            if b.id == req.id and b.state not in FINISHED:
                b.state = Instruction.CANCELLED
                b.reason = req.reason
                return CancelInstructionResponse(True, "")
        return CancelInstructionResponse(False, "no pending instruction with id %d" % req.id)

    def list_(req):
        return ListInstructionsResponse(
            [b for b in buffer if req.include_finished or b.state not in FINISHED])

    rospy.Service("/exchange/add_instruction", AddInstruction, add)
    rospy.Service("/exchange/cancel_instruction", CancelInstruction, cancel)
    rospy.Service("/exchange/list_instructions", ListInstructions, list_)
    rospy.spin()


if __name__ == "__main__":
    main()
