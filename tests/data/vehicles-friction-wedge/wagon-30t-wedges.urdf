<?xml version="1.0"?>
<!--
  wagon-30t-wedges: test data, not a shipped vehicle. The shipped 30 t wagon (vehicles/wagon-30t.urdf:
  same bodies, same spring-dampers) with its secondary viscous damping removed and variable-damping
  friction wedges added at the four secondary spring nests, so that the rail:friction_wedge tag is read,
  checked and built on a whole car by the unit tests (tests/unit/vehicles/test_friction_wedge_vehicle.cpp).
  The wedge values are illustrative [A], not a bogie's published data: two wedges per bogie side,
  45 degree wedge angle, friction coefficients 0.3 on both faces, wedge springs 0.4e6 N/m each (together
  0.8e6 N/m per side, about a ninth of the nest's 7.08e6 N/m).
  Units SI (kg, m, N/m, N.s/m) except axle_load_t (tonnes) and wedge_angle_deg. Car frame as in
  vehicles/wagon-30t.urdf.
-->
<robot name="wagon-30t-wedges" xmlns:rail="https://trackbed.invalid/rail">
  <rail:vehicle type="trailer" axle_load_t="30" length="13.65" fixed_axle_spacing="1.86" bogie_centre_distance="9.926"/>
  <rail:property name="bogie_x" value="4.963"/>
  <rail:property name="wheelset_outer_x" value="5.893"/>
  <rail:property name="wheelset_inner_x" value="4.033"/>
  <rail:property name="car_body_mass" value="112388"/>
  <rail:property name="car_body_ixx" value="143357.1"/>
  <rail:property name="car_body_iyy" value="1645017.9"/>
  <rail:property name="car_body_izz" value="1676584.1"/>
  <rail:property name="primary_kz" value="2.04e+07"/>
  <rail:property name="primary_cz" value="3600"/>
  <rail:property name="secondary_kz" value="7.08e+06"/>
  <rail:property name="secondary_cz" value="0"/>
  <rail:include file="../../../vehicles/common/freight-wagon-bodies.urdf"/>
  <rail:include file="../../../vehicles/common/freight-wagon-viscous-suspension.urdf"/>

  <!-- The wedges stand in the secondary spring nests (same bodies, same points). -->
  <rail:friction_wedge damping="variable" parent="car_body" child="bogie_front" at="4.963 0.978 0.6" count="2" wedge_angle_deg="45" mu_column="0.3" mu_slope="0.3" spring_k="4e5"/>
  <rail:friction_wedge damping="variable" parent="car_body" child="bogie_front" at="4.963 -0.978 0.6" count="2" wedge_angle_deg="45" mu_column="0.3" mu_slope="0.3" spring_k="4e5"/>
  <rail:friction_wedge damping="variable" parent="car_body" child="bogie_rear" at="-4.963 0.978 0.6" count="2" wedge_angle_deg="45" mu_column="0.3" mu_slope="0.3" spring_k="4e5"/>
  <rail:friction_wedge damping="variable" parent="car_body" child="bogie_rear" at="-4.963 -0.978 0.6" count="2" wedge_angle_deg="45" mu_column="0.3" mu_slope="0.3" spring_k="4e5"/>
</robot>
