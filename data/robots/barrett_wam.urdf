<?xml version="1.0"?>
<!-- Barrett WAM 7-DOF with the RBO ball end-effector, written from the built-in model
     (include/ece/robot/wam.hpp): standard DH of RL's barrett-wam-wrist.xml and the RBO joint
     limits (degrees ±150, ±114.5, ±166, [-28.5, 180], [-274.5, 72.75], ±90, ±134.5 as radians).
     Joint i's origin is joint i-1's DH transform Tz(d)·Tx(a)·Rx(alpha), every axis is z, so the
     frame a joint moves in is the DH frame before it (docs/robots.md). wam_flange is the DH
     frame 7 (d7 = 0.06); the ball centre (TCP) is 0.135 further along z.
     Collision: spheres as in the built-in model; its capsules (upper arm, forearm, wrist, hand)
     have no URDF element, so they are written here as enclosing cylinders (capsule segment plus
     both caps) and replaced by the capsules in data/problems/wam_wall_urdf.json's
     "collision_overrides". -->
<robot name="barrett_wam">
  <link name="wam_base">
    <collision name="base">
      <origin xyz="0 0 0.346" rpy="0 0 0"/>
      <geometry><sphere radius="0.15"/></geometry>
    </collision>
  </link>
  <link name="wam_link1">
  </link>
  <link name="wam_link2">
    <collision name="upper_arm">
      <origin xyz="0 -0.275 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.67"/></geometry>
    </collision>
  </link>
  <link name="wam_link3">
    <collision name="elbow">
      <origin xyz="0.045 0 0.55" rpy="-1.5707963267948966 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="wam_link4">
    <collision name="forearm">
      <origin xyz="-0.045 -0.15 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.4"/></geometry>
    </collision>
  </link>
  <link name="wam_link5">
  </link>
  <link name="wam_link6">
    <collision name="wrist">
      <origin xyz="0 -0.03 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.15"/></geometry>
    </collision>
  </link>
  <link name="wam_link7">
  </link>
  <link name="wam_flange">
    <collision name="hand">
      <origin xyz="0 0 0.011000000000000003" rpy="0 0 0"/>
      <geometry><cylinder radius="0.043" length="0.108"/></geometry>
    </collision>
    <collision name="ball_sensor">
      <origin xyz="0 0 0.135" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>
  <link name="wam_tcp">
  </link>
  <joint name="wam_j1" type="revolute">
    <parent link="wam_base"/>
    <child link="wam_link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="30" velocity="2"/>
  </joint>
  <joint name="wam_j2" type="revolute">
    <parent link="wam_link1"/>
    <child link="wam_link2"/>
    <origin xyz="0 0 0.346" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.9984019935335073" upper="1.9984019935335073" effort="30" velocity="2"/>
  </joint>
  <joint name="wam_j3" type="revolute">
    <parent link="wam_link2"/>
    <child link="wam_link3"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.897246558310587" upper="2.897246558310587" effort="30" velocity="2"/>
  </joint>
  <joint name="wam_j4" type="revolute">
    <parent link="wam_link3"/>
    <child link="wam_link4"/>
    <origin xyz="0.045 0 0.55" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.49741883681838395" upper="3.141592653589793" effort="30" velocity="2"/>
  </joint>
  <joint name="wam_j5" type="revolute">
    <parent link="wam_link4"/>
    <child link="wam_link5"/>
    <origin xyz="-0.045 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.790928796724435" upper="1.2697270308258748" effort="30" velocity="2"/>
  </joint>
  <joint name="wam_j6" type="revolute">
    <parent link="wam_link5"/>
    <child link="wam_link6"/>
    <origin xyz="0 0 0.3" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="30" velocity="2"/>
  </joint>
  <joint name="wam_j7" type="revolute">
    <parent link="wam_link6"/>
    <child link="wam_link7"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.3474678439323733" upper="2.3474678439323733" effort="30" velocity="2"/>
  </joint>
  <joint name="wam_flange_joint" type="fixed">
    <parent link="wam_link7"/>
    <child link="wam_flange"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
  </joint>
  <joint name="wam_tcp_joint" type="fixed">
    <parent link="wam_flange"/>
    <child link="wam_tcp"/>
    <origin xyz="0 0 0.135" rpy="0 0 0"/>
  </joint>
</robot>
