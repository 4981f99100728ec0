<?xml version="1.0"?>
<!--
  freight-wagon-viscous-suspension: the primary and secondary suspension of the study's wagons
  (wagon-23t ... wagon-30t, which include this file after freight-wagon-bodies.urdf): linear
  spring-dampers, no friction wedge. What differs between axle loads is given by the wagon file:
    primary_kz, primary_cz       vertical stiffness (N/m) and damping (N.s/m) per axle box
    secondary_kz, secondary_cz   the same per bogie side
    bogie_x, wheelset_outer_x, wheelset_inner_x   the positions of freight-wagon-bodies.urdf (m)
  Units SI (m, N/m, N.s/m). Car frame as in freight-wagon-bodies.urdf; every "at" is an attachment
  point in the car frame at the design position.

  Sources: tags as in freight-wagon-bodies.urdf ([V] the VTCM set '25吨轴重货车', docs/reference/vehicle-parameters.md §1.1;
  [M] literature value, not verified in a primary source; [A] assumed here, with the reason given).
-->
<rail:parts xmlns:rail="https://trackbed.invalid/rail">
  <!-- Primary suspension (axle-box adapter pads), one element per axle box, i.e. per wheel side:
       Kpx 3.6e6, Kpy 3.6e6 N/m [V]; Kpz, Cpz from the wagon file; Cpx = Cpy = 0 as in the source.
       Per axle box: in the same code's suspension equations (physics_modules/suspension.py) each of
       Kpz/Cpz acts once per left/right axle box and the static force per box is the load / 8, so the
       values are per element as given (no conversion).
       Attachment: the axle-box centre, x = wheelset x, y = +-0.978 m [M], z = 0.42 m. -->
  <rail:suspension stage="primary" parent="bogie_front" child="wheelset_1" at="${wheelset_outer_x} 0.978 0.42" kx="3.6e+06" ky="3.6e+06" kz="${primary_kz}" cx="0" cy="0" cz="${primary_cz}"/>
  <rail:suspension stage="primary" parent="bogie_front" child="wheelset_1" at="${wheelset_outer_x} -0.978 0.42" kx="3.6e+06" ky="3.6e+06" kz="${primary_kz}" cx="0" cy="0" cz="${primary_cz}"/>
  <rail:suspension stage="primary" parent="bogie_front" child="wheelset_2" at="${wheelset_inner_x} 0.978 0.42" kx="3.6e+06" ky="3.6e+06" kz="${primary_kz}" cx="0" cy="0" cz="${primary_cz}"/>
  <rail:suspension stage="primary" parent="bogie_front" child="wheelset_2" at="${wheelset_inner_x} -0.978 0.42" kx="3.6e+06" ky="3.6e+06" kz="${primary_kz}" cx="0" cy="0" cz="${primary_cz}"/>
  <rail:suspension stage="primary" parent="bogie_rear" child="wheelset_3" at="-${wheelset_inner_x} 0.978 0.42" kx="3.6e+06" ky="3.6e+06" kz="${primary_kz}" cx="0" cy="0" cz="${primary_cz}"/>
  <rail:suspension stage="primary" parent="bogie_rear" child="wheelset_3" at="-${wheelset_inner_x} -0.978 0.42" kx="3.6e+06" ky="3.6e+06" kz="${primary_kz}" cx="0" cy="0" cz="${primary_cz}"/>
  <rail:suspension stage="primary" parent="bogie_rear" child="wheelset_4" at="-${wheelset_outer_x} 0.978 0.42" kx="3.6e+06" ky="3.6e+06" kz="${primary_kz}" cx="0" cy="0" cz="${primary_cz}"/>
  <rail:suspension stage="primary" parent="bogie_rear" child="wheelset_4" at="-${wheelset_outer_x} -0.978 0.42" kx="3.6e+06" ky="3.6e+06" kz="${primary_kz}" cx="0" cy="0" cz="${primary_cz}"/>

  <!-- Secondary suspension (central spring nests), one element per bogie side:
       Ksx 6.5e6, Ksy 6.5e6 N/m [V]; Ksz, Csz from the wagon file; Csx = Csy = 0 as in the source
       (the friction wedges' damping is not linearised there). Per side: the same code's equations apply
       Ksz once per left and right side of each bogie with static force (car body load) / 4, so no conversion.
       The wedge stage Ksz1 0.769e6 N/m of the source is not modelled (a linear two-stage model).
       Attachment: the spring-nest centre at the bogie centre, y = +-0.978 m [M], z = 0.6 m [A]
       (mid-height between side-frame spring seat and bolster). -->
  <rail:suspension stage="secondary" parent="car_body" child="bogie_front" at="${bogie_x} 0.978 0.6" kx="6.5e+06" ky="6.5e+06" kz="${secondary_kz}" cx="0" cy="0" cz="${secondary_cz}"/>
  <rail:suspension stage="secondary" parent="car_body" child="bogie_front" at="${bogie_x} -0.978 0.6" kx="6.5e+06" ky="6.5e+06" kz="${secondary_kz}" cx="0" cy="0" cz="${secondary_cz}"/>
  <rail:suspension stage="secondary" parent="car_body" child="bogie_rear" at="-${bogie_x} 0.978 0.6" kx="6.5e+06" ky="6.5e+06" kz="${secondary_kz}" cx="0" cy="0" cz="${secondary_cz}"/>
  <rail:suspension stage="secondary" parent="car_body" child="bogie_rear" at="-${bogie_x} -0.978 0.6" kx="6.5e+06" ky="6.5e+06" kz="${secondary_kz}" cx="0" cy="0" cz="${secondary_cz}"/>
</rail:parts>
