<robot name="arm"><link name="link0"></robot
