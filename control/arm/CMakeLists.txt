# control/arm: kinematics and arm control (next commit)
