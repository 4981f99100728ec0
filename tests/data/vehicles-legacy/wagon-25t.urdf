<?xml version="1.0"?>
<!--
  wagon-25t: heavy-haul freight wagon of 25 t axle load (C80-like), one car of the study's train.
  Units SI (kg, m, N/m, N.s/m) except axle_load_t (tonnes). Car frame: origin at the car's centre
  (midway between the bogie centres) at rail-top level, x forward (running direction), y left, z up.
  Every joint origin is the design position of a body's link frame in the car frame; every
  rail:suspension "at" is an attachment point in the car frame at the design position.

  Sources (tags: [T1] study Table 1, docs/reference/study-model.md §3; [V] read in public code, docs/reference/vehicle-parameters.md §1:
  VTCM set '25吨轴重货车' (2099193635/VTCM_simulation configs/standard/vehicle_params.yaml; docs/reference/vehicle-parameters.md §1.1); [M] standard literature value, not verified in a primary source;
  [A] assumed here, with the reason given; [C] computed here from the others).
  Geometry [T1]: fixed axle spacing 1.83 m, bogie centre distance 8.2 m, full length 12 m.
  Mass [C]: total = 4 x 25 t = 100000 kg exactly; weight per metre 4*25*9.81/12 = 81.75 kN/m
  (Table 1 row "mass per metre": 81.67).
-->
<robot name="wagon-25t" xmlns:rail="https://trackbed.invalid/rail">
  <!-- rail:vehicle: axle load and Table 1 geometry [T1]; the loader checks them against the links and joints. -->
  <rail:vehicle type="trailer" axle_load_t="25" length="12" fixed_axle_spacing="1.83" bogie_centre_distance="8.2"/>

  <!-- The car's reference frame (moves along the track with the train); no mass. -->
  <link name="track"/>

  <!-- Car body. Mass [C] = 100000 - 2 x 1516 (bogies) - 4 x 1145 (wheelsets) = 92388 kg.
       Inertias [C] scaled from the [V] 25 t set (Mc 90000 kg; Jcx 1.148e5, Jcy 1.381e6, Jcz 1.4075e6 kg.m2,
       a 13.976 m car [M]): Jcx x (Mc/90000); Jcy, Jcz x (Mc/90000) x (L/13.976)^2 (same section, length scaled).
       CG height 2.0 m above rail top [A]: loaded heavy-haul wagons are quoted at about 2.0 m [M]. -->
  <link name="car_body">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="92388"/>
      <inertia ixx="117846" iyy="1045113.5" izz="1065168.1" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="car_body_joint" type="floating">
    <parent link="track"/>
    <child link="car_body"/>
    <origin xyz="0 0 2"/>
  </joint>

  <!-- bogie_front: three-piece bogie lumped into one body (two side frames + bolster) [V]:
       mass 2 x 460 + 596 = 1516 kg; side frame J1y 192, J1z 175, bolster JBz 244 kg.m2 [V];
       side frames at y = +-0.978 m (journal centre distance 1956 mm [M]); the bolster's inertia about its own
       long (y) axis is neglected. Ixx = 2 x 460 x 0.978^2 + 244, Iyy = 2 x 192, Izz = 2 x (175 + 460 x 0.978^2) + 244 [C].
       CG at axle-centre height 0.42 m [A]: the side frames, most of the mass, are centred on the journals. -->
  <link name="bogie_front">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1516"/>
      <inertia ixx="1124" iyy="384" izz="1474" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="bogie_front_joint" type="floating">
    <parent link="track"/>
    <child link="bogie_front"/>
    <origin xyz="4.1 0 0.42"/>
  </joint>

  <!-- bogie_rear: three-piece bogie lumped into one body (two side frames + bolster) [V]:
       mass 2 x 460 + 596 = 1516 kg; side frame J1y 192, J1z 175, bolster JBz 244 kg.m2 [V];
       side frames at y = +-0.978 m (journal centre distance 1956 mm [M]); the bolster's inertia about its own
       long (y) axis is neglected. Ixx = 2 x 460 x 0.978^2 + 244, Iyy = 2 x 192, Izz = 2 x (175 + 460 x 0.978^2) + 244 [C].
       CG at axle-centre height 0.42 m [A]: the side frames, most of the mass, are centred on the journals. -->
  <link name="bogie_rear">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1516"/>
      <inertia ixx="1124" iyy="384" izz="1474" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="bogie_rear_joint" type="floating">
    <parent link="track"/>
    <child link="bogie_rear"/>
    <origin xyz="-4.1 0 0.42"/>
  </joint>

  <!-- wheelset_1: mass 1145 kg, Jwx 700, Jwy (spin axis) 100, Jwz 700 kg.m2 [V]; wheel radius 0.42 m [V]
       (840 mm freight wheel); tread profile LM, the Chinese worn-shape freight tread [M]; contact half spacing
       0.7465 m = half the 1493 mm distance between the rolling circles of a 1435 mm gauge wheelset [M].
       Joint origin z = wheel radius, so the lowest point of each wheel is on the rail top (z = 0). -->
  <link name="wheelset_1">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1145"/>
      <inertia ixx="700" iyy="100" izz="700" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="wheelset_1_joint" type="floating">
    <parent link="track"/>
    <child link="wheelset_1"/>
    <origin xyz="5.015 0 0.42"/>
  </joint>
  <rail:wheelset link="wheelset_1" radius="0.42" profile="LM" contact_half_spacing="0.7465"/>

  <!-- wheelset_2: mass 1145 kg, Jwx 700, Jwy (spin axis) 100, Jwz 700 kg.m2 [V]; wheel radius 0.42 m [V]
       (840 mm freight wheel); tread profile LM, the Chinese worn-shape freight tread [M]; contact half spacing
       0.7465 m = half the 1493 mm distance between the rolling circles of a 1435 mm gauge wheelset [M].
       Joint origin z = wheel radius, so the lowest point of each wheel is on the rail top (z = 0). -->
  <link name="wheelset_2">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1145"/>
      <inertia ixx="700" iyy="100" izz="700" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="wheelset_2_joint" type="floating">
    <parent link="track"/>
    <child link="wheelset_2"/>
    <origin xyz="3.185 0 0.42"/>
  </joint>
  <rail:wheelset link="wheelset_2" radius="0.42" profile="LM" contact_half_spacing="0.7465"/>

  <!-- wheelset_3: mass 1145 kg, Jwx 700, Jwy (spin axis) 100, Jwz 700 kg.m2 [V]; wheel radius 0.42 m [V]
       (840 mm freight wheel); tread profile LM, the Chinese worn-shape freight tread [M]; contact half spacing
       0.7465 m = half the 1493 mm distance between the rolling circles of a 1435 mm gauge wheelset [M].
       Joint origin z = wheel radius, so the lowest point of each wheel is on the rail top (z = 0). -->
  <link name="wheelset_3">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1145"/>
      <inertia ixx="700" iyy="100" izz="700" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="wheelset_3_joint" type="floating">
    <parent link="track"/>
    <child link="wheelset_3"/>
    <origin xyz="-3.185 0 0.42"/>
  </joint>
  <rail:wheelset link="wheelset_3" radius="0.42" profile="LM" contact_half_spacing="0.7465"/>

  <!-- wheelset_4: mass 1145 kg, Jwx 700, Jwy (spin axis) 100, Jwz 700 kg.m2 [V]; wheel radius 0.42 m [V]
       (840 mm freight wheel); tread profile LM, the Chinese worn-shape freight tread [M]; contact half spacing
       0.7465 m = half the 1493 mm distance between the rolling circles of a 1435 mm gauge wheelset [M].
       Joint origin z = wheel radius, so the lowest point of each wheel is on the rail top (z = 0). -->
  <link name="wheelset_4">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1145"/>
      <inertia ixx="700" iyy="100" izz="700" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="wheelset_4_joint" type="floating">
    <parent link="track"/>
    <child link="wheelset_4"/>
    <origin xyz="-5.015 0 0.42"/>
  </joint>
  <rail:wheelset link="wheelset_4" radius="0.42" profile="LM" contact_half_spacing="0.7465"/>

  <!-- Primary suspension (axle-box adapter pads), one element per axle box, i.e. per wheel side:
       Kpx 3.6e6, Kpy 3.6e6, Kpz 17e6 N/m, Cpz 3e3 N.s/m [V]; Cpx = Cpy = 0 as in the source.
       Per axle box: in the same code's suspension equations (physics_modules/suspension.py) each of
       Kpz/Cpz acts once per left/right axle box and the static force per box is the load / 8, so the
       values are per element as given (no conversion).
       Attachment: the axle-box centre, x = wheelset x, y = +-0.978 m [M], z = 0.42 m. -->
  <rail:suspension stage="primary" parent="bogie_front" child="wheelset_1" at="5.015 0.978 0.42" kx="3.6e+06" ky="3.6e+06" kz="1.7e+07" cx="0" cy="0" cz="3000"/>
  <rail:suspension stage="primary" parent="bogie_front" child="wheelset_1" at="5.015 -0.978 0.42" kx="3.6e+06" ky="3.6e+06" kz="1.7e+07" cx="0" cy="0" cz="3000"/>
  <rail:suspension stage="primary" parent="bogie_front" child="wheelset_2" at="3.185 0.978 0.42" kx="3.6e+06" ky="3.6e+06" kz="1.7e+07" cx="0" cy="0" cz="3000"/>
  <rail:suspension stage="primary" parent="bogie_front" child="wheelset_2" at="3.185 -0.978 0.42" kx="3.6e+06" ky="3.6e+06" kz="1.7e+07" cx="0" cy="0" cz="3000"/>
  <rail:suspension stage="primary" parent="bogie_rear" child="wheelset_3" at="-3.185 0.978 0.42" kx="3.6e+06" ky="3.6e+06" kz="1.7e+07" cx="0" cy="0" cz="3000"/>
  <rail:suspension stage="primary" parent="bogie_rear" child="wheelset_3" at="-3.185 -0.978 0.42" kx="3.6e+06" ky="3.6e+06" kz="1.7e+07" cx="0" cy="0" cz="3000"/>
  <rail:suspension stage="primary" parent="bogie_rear" child="wheelset_4" at="-5.015 0.978 0.42" kx="3.6e+06" ky="3.6e+06" kz="1.7e+07" cx="0" cy="0" cz="3000"/>
  <rail:suspension stage="primary" parent="bogie_rear" child="wheelset_4" at="-5.015 -0.978 0.42" kx="3.6e+06" ky="3.6e+06" kz="1.7e+07" cx="0" cy="0" cz="3000"/>

  <!-- Secondary suspension (central spring nests), one element per bogie side:
       Ksx 6.5e6, Ksy 6.5e6, Ksz 5.9e6 N/m, Csz 3e3 N.s/m [V]; Csx = Csy = 0 as in the source
       (the friction wedges' damping is not linearised there). Per side: the same code's equations apply
       Ksz once per left and right side of each bogie with static force (car body load) / 4, so no conversion.
       The wedge stage Ksz1 0.769e6 N/m of the source is not modelled (a linear two-stage model).
       Attachment: the spring-nest centre at the bogie centre, y = +-0.978 m [M], z = 0.6 m [A]
       (mid-height between side-frame spring seat and bolster). -->
  <rail:suspension stage="secondary" parent="car_body" child="bogie_front" at="4.1 0.978 0.6" kx="6.5e+06" ky="6.5e+06" kz="5.9e+06" cx="0" cy="0" cz="3000"/>
  <rail:suspension stage="secondary" parent="car_body" child="bogie_front" at="4.1 -0.978 0.6" kx="6.5e+06" ky="6.5e+06" kz="5.9e+06" cx="0" cy="0" cz="3000"/>
  <rail:suspension stage="secondary" parent="car_body" child="bogie_rear" at="-4.1 0.978 0.6" kx="6.5e+06" ky="6.5e+06" kz="5.9e+06" cx="0" cy="0" cz="3000"/>
  <rail:suspension stage="secondary" parent="car_body" child="bogie_rear" at="-4.1 -0.978 0.6" kx="6.5e+06" ky="6.5e+06" kz="5.9e+06" cx="0" cy="0" cz="3000"/>
</robot>
