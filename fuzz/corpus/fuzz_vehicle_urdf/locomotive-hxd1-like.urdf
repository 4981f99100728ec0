<?xml version="1.0"?>
<!--
  locomotive-hxd1-like: one section of an HXD1-like heavy-haul electric locomotive (Bo-Bo, motor car).
  Not a validated HXD1 model: geometry and mass are HXD1's published figures as remembered [M],
  component values are a Chinese locomotive set read in public code [V] (VTCM set '提速机车' (2099193635/VTCM_simulation configs/standard/vehicle_params.yaml);
  docs/reference/vehicle-parameters.md §2), adapted as stated below.
  Units SI except axle_load_t (tonnes). Car frame: origin at the section's centre (midway between the
  bogie centres) at rail-top level, x forward, y left, z up; joint origins and "at" points are in it.
  Tags: [V] read in public code, [M] literature value not verified in a primary source,
  [A] assumed here (reason given), [C] computed here.
  Geometry [M]: 25 t axle load (100 t per section), bogie centre distance 9.0 m, bogie wheelbase 2.8 m,
  about 35.2 m over couplers for two sections (17.6 m per section), 1250 mm wheels.
  Mass [C]: total 4 x 25 t = 100000 kg exactly.
-->
<robot name="locomotive-hxd1-like" xmlns:rail="https://trackbed.invalid/rail">
  <rail:vehicle type="motor" axle_load_t="25" length="17.6" fixed_axle_spacing="2.8" bogie_centre_distance="9"/>

  <!-- The car's reference frame (moves along the track with the train); no mass. -->
  <link name="track"/>

  <!-- Car body. Mass [C] = 100000 - 2 x 20563 (bogies) - 4 x 3239 (wheelsets) = 45918 kg (the
       source set's own body, 63400 kg, would exceed the 100 t section; the bogies with their traction
       motors and the wheelsets are kept as in the source). Inertias [C] from the source set (Jcx 1.435e5,
       Jcy 1.521e6, Jcz 1.718e6 kg.m2, bogie centres 2 x 5.39 m): Jcx x (Mc/63400); Jcy, Jcz
       x (Mc/63400) x (9.0/10.78)^2. CG height 1.75 m [A] (typical of electric locomotives). -->
  <link name="car_body">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="45918"/>
      <inertia ixx="103931.1" iyy="767839.4" izz="867290" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="car_body_joint" type="floating">
    <parent link="track"/>
    <child link="car_body"/>
    <origin xyz="0 0 1.75"/>
  </joint>

  <!-- bogie_front: bogie frame with its share of the traction motors: mass 20563 kg, Jtx 7370, Jty 73274,
       Jtz 78243 kg.m2 [V] (kept as given although the source's wheelbase is 4.3 m). CG at axle height [A]. -->
  <link name="bogie_front">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="20563"/>
      <inertia ixx="7370" iyy="73274" izz="78243" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="bogie_front_joint" type="floating">
    <parent link="track"/>
    <child link="bogie_front"/>
    <origin xyz="4.5 0 0.625"/>
  </joint>

  <!-- bogie_rear: bogie frame with its share of the traction motors: mass 20563 kg, Jtx 7370, Jty 73274,
       Jtz 78243 kg.m2 [V] (kept as given although the source's wheelbase is 4.3 m). CG at axle height [A]. -->
  <link name="bogie_rear">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="20563"/>
      <inertia ixx="7370" iyy="73274" izz="78243" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="bogie_rear_joint" type="floating">
    <parent link="track"/>
    <child link="bogie_rear"/>
    <origin xyz="-4.5 0 0.625"/>
  </joint>

  <!-- wheelset_1: mass 3239 kg, Jwx 2450, Jwy 405, Jwz 2450 kg.m2 [V]; radius 0.625 m [V] (1250 mm
       wheels, also HXD1's [M]); tread JM3, the Chinese locomotive tread [M]; contact half spacing 0.7465 m [M]
       (half the 1493 mm rolling-circle distance). Joint origin z = radius: wheels rest on the rail top. -->
  <link name="wheelset_1">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="3239"/>
      <inertia ixx="2450" iyy="405" izz="2450" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="wheelset_1_joint" type="floating">
    <parent link="track"/>
    <child link="wheelset_1"/>
    <origin xyz="5.9 0 0.625"/>
  </joint>
  <rail:wheelset link="wheelset_1" radius="0.625" profile="JM3" contact_half_spacing="0.7465"/>

  <!-- wheelset_2: mass 3239 kg, Jwx 2450, Jwy 405, Jwz 2450 kg.m2 [V]; radius 0.625 m [V] (1250 mm
       wheels, also HXD1's [M]); tread JM3, the Chinese locomotive tread [M]; contact half spacing 0.7465 m [M]
       (half the 1493 mm rolling-circle distance). Joint origin z = radius: wheels rest on the rail top. -->
  <link name="wheelset_2">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="3239"/>
      <inertia ixx="2450" iyy="405" izz="2450" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="wheelset_2_joint" type="floating">
    <parent link="track"/>
    <child link="wheelset_2"/>
    <origin xyz="3.1 0 0.625"/>
  </joint>
  <rail:wheelset link="wheelset_2" radius="0.625" profile="JM3" contact_half_spacing="0.7465"/>

  <!-- wheelset_3: mass 3239 kg, Jwx 2450, Jwy 405, Jwz 2450 kg.m2 [V]; radius 0.625 m [V] (1250 mm
       wheels, also HXD1's [M]); tread JM3, the Chinese locomotive tread [M]; contact half spacing 0.7465 m [M]
       (half the 1493 mm rolling-circle distance). Joint origin z = radius: wheels rest on the rail top. -->
  <link name="wheelset_3">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="3239"/>
      <inertia ixx="2450" iyy="405" izz="2450" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="wheelset_3_joint" type="floating">
    <parent link="track"/>
    <child link="wheelset_3"/>
    <origin xyz="-3.1 0 0.625"/>
  </joint>
  <rail:wheelset link="wheelset_3" radius="0.625" profile="JM3" contact_half_spacing="0.7465"/>

  <!-- wheelset_4: mass 3239 kg, Jwx 2450, Jwy 405, Jwz 2450 kg.m2 [V]; radius 0.625 m [V] (1250 mm
       wheels, also HXD1's [M]); tread JM3, the Chinese locomotive tread [M]; contact half spacing 0.7465 m [M]
       (half the 1493 mm rolling-circle distance). Joint origin z = radius: wheels rest on the rail top. -->
  <link name="wheelset_4">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="3239"/>
      <inertia ixx="2450" iyy="405" izz="2450" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="wheelset_4_joint" type="floating">
    <parent link="track"/>
    <child link="wheelset_4"/>
    <origin xyz="-5.9 0 0.625"/>
  </joint>
  <rail:wheelset link="wheelset_4" radius="0.625" profile="JM3" contact_half_spacing="0.7465"/>

  <!-- Primary suspension, one element per axle box (per wheel side): Kpx 20e6, Kpy 5.5e6, Kpz 2.15e6 N/m,
       Cpz 80e3 N.s/m, Cpx = Cpy = 0 [V]. Per axle box as in the same code's equations (static force per
       box = load / 8), so no conversion. Attachment: axle box, y = +-1.0 m [A], at axle height. -->
  <rail:suspension stage="primary" parent="bogie_front" child="wheelset_1" at="5.9 1 0.625" kx="2e+07" ky="5.5e+06" kz="2.15e+06" cx="0" cy="0" cz="80000"/>
  <rail:suspension stage="primary" parent="bogie_front" child="wheelset_1" at="5.9 -1 0.625" kx="2e+07" ky="5.5e+06" kz="2.15e+06" cx="0" cy="0" cz="80000"/>
  <rail:suspension stage="primary" parent="bogie_front" child="wheelset_2" at="3.1 1 0.625" kx="2e+07" ky="5.5e+06" kz="2.15e+06" cx="0" cy="0" cz="80000"/>
  <rail:suspension stage="primary" parent="bogie_front" child="wheelset_2" at="3.1 -1 0.625" kx="2e+07" ky="5.5e+06" kz="2.15e+06" cx="0" cy="0" cz="80000"/>
  <rail:suspension stage="primary" parent="bogie_rear" child="wheelset_3" at="-3.1 1 0.625" kx="2e+07" ky="5.5e+06" kz="2.15e+06" cx="0" cy="0" cz="80000"/>
  <rail:suspension stage="primary" parent="bogie_rear" child="wheelset_3" at="-3.1 -1 0.625" kx="2e+07" ky="5.5e+06" kz="2.15e+06" cx="0" cy="0" cz="80000"/>
  <rail:suspension stage="primary" parent="bogie_rear" child="wheelset_4" at="-5.9 1 0.625" kx="2e+07" ky="5.5e+06" kz="2.15e+06" cx="0" cy="0" cz="80000"/>
  <rail:suspension stage="primary" parent="bogie_rear" child="wheelset_4" at="-5.9 -1 0.625" kx="2e+07" ky="5.5e+06" kz="2.15e+06" cx="0" cy="0" cz="80000"/>

  <!-- Secondary suspension (flexicoil springs and dampers), one element per bogie side: Ksx 426e3,
       Ksy 426e3, Ksz 1.596e6 N/m, Csx 0, Csy 90e3, Csz 120e3 N.s/m [V]; per side (static force = car
       body load / 4 in the same code), no conversion. Attachment: bogie centre, y = +-1.0 m [A],
       z = 0.95 m [A] (mid-height of the spring stack). -->
  <rail:suspension stage="secondary" parent="car_body" child="bogie_front" at="4.5 1 0.95" kx="426000" ky="426000" kz="1.596e+06" cx="0" cy="90000" cz="120000"/>
  <rail:suspension stage="secondary" parent="car_body" child="bogie_front" at="4.5 -1 0.95" kx="426000" ky="426000" kz="1.596e+06" cx="0" cy="90000" cz="120000"/>
  <rail:suspension stage="secondary" parent="car_body" child="bogie_rear" at="-4.5 1 0.95" kx="426000" ky="426000" kz="1.596e+06" cx="0" cy="90000" cz="120000"/>
  <rail:suspension stage="secondary" parent="car_body" child="bogie_rear" at="-4.5 -1 0.95" kx="426000" ky="426000" kz="1.596e+06" cx="0" cy="90000" cz="120000"/>
</robot>
