# lag's kinematics and dynamics checked against MuJoCo
