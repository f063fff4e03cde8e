<mujoco model="tiny02">
  <compiler meshdir="meshes" texturedir="textures" angle="degree"/>
  <visual>
    <global offwidth="1024" offheight="1024" fovy="60"/>
    <quality offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.38 0.38 0.38" specular="0.05 0.05 0.05"/>
    <map znear="0.002" zfar="10"/>
  </visual>
  <statistic center="4.4 3.125 1.4" extent="5.397"/>
  <default>
    <geom type="mesh" contype="0" conaffinity="0"/>
    <mesh inertia="shell"/>
  </default>
  <asset>
    <texture name="tex_floor_r0" type="2d" file="floor_r0.png"/>
    <texture name="tex_floor_r1" type="2d" file="floor_r1.png"/>
    <texture name="tex_floor_r2" type="2d" file="floor_r2.png"/>
    <texture name="tex_floor_r3" type="2d" file="floor_r3.png"/>
    <texture name="tex_floor_r4" type="2d" file="floor_r4.png"/>
    <texture name="tex_wall_r0" type="2d" file="wall_r0.png"/>
    <material name="mat_floor_r0" texture="tex_floor_r0" rgba="1 1 1 1" specular="0.4" shininess="0.6"/>
    <material name="mat_wall_r0" texture="tex_wall_r0" rgba="1 1 1 1" specular="0.4" shininess="0.6"/>
    <material name="mat_floor_r1" texture="tex_floor_r1" rgba="1 1 1 1" specular="0.2" shininess="0.3"/>
    <material name="mat_wall_r1" rgba="0.8136 0.5988 0.544 1" specular="0.1" shininess="0.2"/>
    <material name="mat_floor_r2" texture="tex_floor_r2" rgba="1 1 1 1" specular="0.2" shininess="0.3"/>
    <material name="mat_wall_r2" rgba="0.84 0.7908 0.6308 1" specular="0.1" shininess="0.2"/>
    <material name="mat_floor_r3" texture="tex_floor_r3" rgba="1 1 1 1" specular="0.3" shininess="0.5"/>
    <material name="mat_wall_r3" rgba="0.8883 0.8853 0.8602 1" specular="0.1" shininess="0.2"/>
    <material name="mat_floor_r4" texture="tex_floor_r4" rgba="1 1 1 1" specular="0" shininess="0"/>
    <material name="mat_wall_r4" rgba="0.6265 0.7313 0.8011 1" specular="0.1" shininess="0.2"/>
    <material name="mat_ceiling" rgba="0.95 0.95 0.94 1" specular="0.1" shininess="0.2"/>
    <material name="mat_exterior" rgba="0.85 0.84 0.8 1" specular="0.1" shininess="0.2"/>
    <material name="mat_thresholds" rgba="0.55 0.42 0.3 1" specular="0.1" shininess="0.2"/>
    <material name="mat_door_frames" rgba="0.96 0.95 0.92 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_toilet_ceramic" rgba="0.96 0.96 0.96 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_toilet_seat" rgba="0.82 0.72 0.58 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_sink_body" rgba="0.82 0.72 0.58 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_sink_basin" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_sink_mirror" rgba="0.75 0.82 0.85 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_shower_tray" rgba="0.96 0.96 0.96 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_shower_metal" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_shower_glass" rgba="0.7 0.85 0.9 0.35" specular="0.1" shininess="0.2"/>
    <material name="mat_o3_washing_machine_body" rgba="0.93 0.93 0.91 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o3_washing_machine_panel" rgba="0.837 0.837 0.819 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o3_washing_machine_trim" rgba="0.6975 0.6975 0.6825 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o3_washing_machine_display" rgba="0.1 0.2 0.25 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o3_washing_machine_chrome" rgba="0.74 0.75 0.77 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o3_washing_machine_door0.165" rgba="0.2 0.24 0.28 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o3_washing_machine_door0.12" rgba="0.42 0.5 0.56 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o4_dining_table_top" rgba="0.7 0.55 0.38 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o5_chair_frame" rgba="0.7 0.55 0.38 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o6_chair_frame" rgba="0.36 0.24 0.16 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o7_plant_pot" rgba="0.2 0.22 0.25 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o7_plant_rim" rgba="0.62 0.32 0.2 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o7_plant_soil" rgba="0.25 0.17 0.11 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o7_plant_leaves0" rgba="0.3 0.55 0.22 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o7_plant_leaves1" rgba="0.375 0.6875 0.275 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o8_sofa_base" rgba="0.28 0.3 0.36 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o8_sofa_feet" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o8_sofa_cushion" rgba="0.3304 0.354 0.4248 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o8_sofa_pillow" rgba="0.7 0.65 0.55 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o9_coffee_table_top" rgba="0.25 0.18 0.14 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o10_armchair_base" rgba="0.45 0.5 0.58 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o10_armchair_feet" rgba="0.55 0.38 0.24 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o10_armchair_cushion" rgba="0.531 0.59 0.6844 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o10_armchair_pillow" rgba="0.93 0.93 0.91 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o11_rug_rug" rgba="0.7 0.65 0.55 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o11_rug_band" rgba="0.9 0.85 0.7 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o11_rug_band2" rgba="0.28 0.3 0.36 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o11_rug_medallion" rgba="0.9 0.85 0.7 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o11_rug_medallion2" rgba="0.7 0.65 0.55 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o11_rug_fringe" rgba="0.9 0.85 0.7 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o12_picture_frame" rgba="0.8 0.7 0.3 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o12_picture_canvas" rgba="0.92 0.9 0.84 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o12_picture_paint" rgba="0.7 0.65 0.55 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o13_fridge_body" rgba="0.6512 0.66 0.6776 1" specular="0.6" shininess="0.6"/>
    <material name="mat_o13_fridge_kick" rgba="0.05 0.05 0.05 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o13_fridge_door" rgba="0.74 0.75 0.77 1" specular="0.6" shininess="0.6"/>
    <material name="mat_o13_fridge_handle" rgba="0.3 0.3 0.32 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o13_fridge_gap" rgba="0.04 0.04 0.04 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o13_fridge_dispenser" rgba="0.15 0.15 0.17 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o13_fridge_display" rgba="0.3 0.6 0.9 1" specular="0.1" shininess="0.2" emission="0.6"/>
    <material name="mat_o14_stove_body" rgba="0.93 0.93 0.91 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o14_stove_top" rgba="0.06 0.06 0.07 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o14_stove_knob" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o14_stove_display" rgba="0.1 0.25 0.3 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o14_stove_burner" rgba="0.3 0.3 0.32 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o14_stove_cap" rgba="0.5 0.5 0.52 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o14_stove_grate" rgba="0.12 0.12 0.13 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o14_stove_door" rgba="0.8835 0.8835 0.8645 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o14_stove_window" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o14_stove_handle" rgba="0.74 0.75 0.77 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o14_stove_trim" rgba="0.744 0.744 0.728 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o15_sink_body" rgba="0.7 0.55 0.38 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o15_sink_top" rgba="0.85 0.82 0.78 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o15_sink_basin" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o16_bed_frame" rgba="0.25 0.18 0.14 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o16_bed_post" rgba="0.25 0.18 0.14 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o16_bed_sheet" rgba="0.93 0.93 0.91 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o16_bed_duvet" rgba="0.7 0.65 0.55 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o16_bed_fold" rgba="0.945 0.8775 0.7425 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o16_bed_patch3" rgba="0.62 0.3 0.28 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o16_bed_patch2" rgba="0.93 0.93 0.91 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o16_bed_patch1" rgba="0.28 0.3 0.36 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o16_bed_patch0" rgba="0.91 0.845 0.715 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o16_bed_pillow" rgba="0.93 0.93 0.91 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o17_wardrobe_body" rgba="0.4675 0.323 0.204 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o17_wardrobe_trim" rgba="0.33 0.228 0.144 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o17_wardrobe_door" rgba="0.594 0.4104 0.2592 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o17_wardrobe_panel" rgba="0.506 0.3496 0.2208 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o17_wardrobe_metal" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o18_rug_rug" rgba="0.35 0.45 0.35 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o18_rug_band" rgba="0.85 0.8 0.72 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o18_rug_band2" rgba="0.62 0.3 0.28 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o18_rug_medallion" rgba="0.85 0.8 0.72 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o18_rug_medallion2" rgba="0.35 0.45 0.35 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o18_rug_fringe" rgba="0.85 0.8 0.72 1" specular="0.1" shininess="0.2"/>
    <mesh name="floor_r0" file="floor_r0.obj"/>
    <mesh name="wall_r0" file="wall_r0.obj"/>
    <mesh name="floor_r1" file="floor_r1.obj"/>
    <mesh name="wall_r1" file="wall_r1.obj"/>
    <mesh name="floor_r2" file="floor_r2.obj"/>
    <mesh name="wall_r2" file="wall_r2.obj"/>
    <mesh name="floor_r3" file="floor_r3.obj"/>
    <mesh name="wall_r3" file="wall_r3.obj"/>
    <mesh name="floor_r4" file="floor_r4.obj"/>
    <mesh name="wall_r4" file="wall_r4.obj"/>
    <mesh name="ceiling" file="ceiling.obj"/>
    <mesh name="exterior" file="exterior.obj"/>
    <mesh name="thresholds" file="thresholds.obj"/>
    <mesh name="door_frames" file="door_frames.obj"/>
    <mesh name="o0_toilet_ceramic" file="o0_toilet_ceramic.obj"/>
    <mesh name="o0_toilet_seat" file="o0_toilet_seat.obj"/>
    <mesh name="o1_sink_body" file="o1_sink_body.obj"/>
    <mesh name="o1_sink_basin" file="o1_sink_basin.obj"/>
    <mesh name="o1_sink_mirror" file="o1_sink_mirror.obj"/>
    <mesh name="o2_shower_tray" file="o2_shower_tray.obj"/>
    <mesh name="o2_shower_metal" file="o2_shower_metal.obj"/>
    <mesh name="o2_shower_glass" file="o2_shower_glass.obj"/>
    <mesh name="o3_washing_machine_body" file="o3_washing_machine_body.obj"/>
    <mesh name="o3_washing_machine_panel" file="o3_washing_machine_panel.obj"/>
    <mesh name="o3_washing_machine_trim" file="o3_washing_machine_trim.obj"/>
    <mesh name="o3_washing_machine_display" file="o3_washing_machine_display.obj"/>
    <mesh name="o3_washing_machine_chrome" file="o3_washing_machine_chrome.obj"/>
    <mesh name="o3_washing_machine_door0.165" file="o3_washing_machine_door0.165.obj"/>
    <mesh name="o3_washing_machine_door0.12" file="o3_washing_machine_door0.12.obj"/>
    <mesh name="o4_dining_table_top" file="o4_dining_table_top.obj"/>
    <mesh name="o5_chair_frame" file="o5_chair_frame.obj"/>
    <mesh name="o6_chair_frame" file="o6_chair_frame.obj"/>
    <mesh name="o7_plant_pot" file="o7_plant_pot.obj"/>
    <mesh name="o7_plant_rim" file="o7_plant_rim.obj"/>
    <mesh name="o7_plant_soil" file="o7_plant_soil.obj"/>
    <mesh name="o7_plant_leaves0" file="o7_plant_leaves0.obj"/>
    <mesh name="o7_plant_leaves1" file="o7_plant_leaves1.obj"/>
    <mesh name="o8_sofa_base" file="o8_sofa_base.obj"/>
    <mesh name="o8_sofa_feet" file="o8_sofa_feet.obj"/>
    <mesh name="o8_sofa_cushion" file="o8_sofa_cushion.obj"/>
    <mesh name="o8_sofa_pillow" file="o8_sofa_pillow.obj"/>
    <mesh name="o9_coffee_table_top" file="o9_coffee_table_top.obj"/>
    <mesh name="o10_armchair_base" file="o10_armchair_base.obj"/>
    <mesh name="o10_armchair_feet" file="o10_armchair_feet.obj"/>
    <mesh name="o10_armchair_cushion" file="o10_armchair_cushion.obj"/>
    <mesh name="o10_armchair_pillow" file="o10_armchair_pillow.obj"/>
    <mesh name="o11_rug_rug" file="o11_rug_rug.obj"/>
    <mesh name="o11_rug_band" file="o11_rug_band.obj"/>
    <mesh name="o11_rug_band2" file="o11_rug_band2.obj"/>
    <mesh name="o11_rug_medallion" file="o11_rug_medallion.obj"/>
    <mesh name="o11_rug_medallion2" file="o11_rug_medallion2.obj"/>
    <mesh name="o11_rug_fringe" file="o11_rug_fringe.obj"/>
    <mesh name="o12_picture_frame" file="o12_picture_frame.obj"/>
    <mesh name="o12_picture_canvas" file="o12_picture_canvas.obj"/>
    <mesh name="o12_picture_paint" file="o12_picture_paint.obj"/>
    <mesh name="o13_fridge_body" file="o13_fridge_body.obj"/>
    <mesh name="o13_fridge_kick" file="o13_fridge_kick.obj"/>
    <mesh name="o13_fridge_door" file="o13_fridge_door.obj"/>
    <mesh name="o13_fridge_handle" file="o13_fridge_handle.obj"/>
    <mesh name="o13_fridge_gap" file="o13_fridge_gap.obj"/>
    <mesh name="o13_fridge_dispenser" file="o13_fridge_dispenser.obj"/>
    <mesh name="o13_fridge_display" file="o13_fridge_display.obj"/>
    <mesh name="o14_stove_body" file="o14_stove_body.obj"/>
    <mesh name="o14_stove_top" file="o14_stove_top.obj"/>
    <mesh name="o14_stove_knob" file="o14_stove_knob.obj"/>
    <mesh name="o14_stove_display" file="o14_stove_display.obj"/>
    <mesh name="o14_stove_burner" file="o14_stove_burner.obj"/>
    <mesh name="o14_stove_cap" file="o14_stove_cap.obj"/>
    <mesh name="o14_stove_grate" file="o14_stove_grate.obj"/>
    <mesh name="o14_stove_door" file="o14_stove_door.obj"/>
    <mesh name="o14_stove_window" file="o14_stove_window.obj"/>
    <mesh name="o14_stove_handle" file="o14_stove_handle.obj"/>
    <mesh name="o14_stove_trim" file="o14_stove_trim.obj"/>
    <mesh name="o15_sink_body" file="o15_sink_body.obj"/>
    <mesh name="o15_sink_top" file="o15_sink_top.obj"/>
    <mesh name="o15_sink_basin" file="o15_sink_basin.obj"/>
    <mesh name="o16_bed_frame" file="o16_bed_frame.obj"/>
    <mesh name="o16_bed_post" file="o16_bed_post.obj"/>
    <mesh name="o16_bed_sheet" file="o16_bed_sheet.obj"/>
    <mesh name="o16_bed_duvet" file="o16_bed_duvet.obj"/>
    <mesh name="o16_bed_fold" file="o16_bed_fold.obj"/>
    <mesh name="o16_bed_patch3" file="o16_bed_patch3.obj"/>
    <mesh name="o16_bed_patch2" file="o16_bed_patch2.obj"/>
    <mesh name="o16_bed_patch1" file="o16_bed_patch1.obj"/>
    <mesh name="o16_bed_patch0" file="o16_bed_patch0.obj"/>
    <mesh name="o16_bed_pillow" file="o16_bed_pillow.obj"/>
    <mesh name="o17_wardrobe_body" file="o17_wardrobe_body.obj"/>
    <mesh name="o17_wardrobe_trim" file="o17_wardrobe_trim.obj"/>
    <mesh name="o17_wardrobe_door" file="o17_wardrobe_door.obj"/>
    <mesh name="o17_wardrobe_panel" file="o17_wardrobe_panel.obj"/>
    <mesh name="o17_wardrobe_metal" file="o17_wardrobe_metal.obj"/>
    <mesh name="o18_rug_rug" file="o18_rug_rug.obj"/>
    <mesh name="o18_rug_band" file="o18_rug_band.obj"/>
    <mesh name="o18_rug_band2" file="o18_rug_band2.obj"/>
    <mesh name="o18_rug_medallion" file="o18_rug_medallion.obj"/>
    <mesh name="o18_rug_medallion2" file="o18_rug_medallion2.obj"/>
    <mesh name="o18_rug_fringe" file="o18_rug_fringe.obj"/>
  </asset>
  <worldbody>
    <light type="directional" dir="-0.35 -0.55 -0.76" castshadow="false" diffuse="0.32 0.32 0.32" specular="0 0 0"/>
    <light type="directional" dir="0.6 0.25 -0.76" castshadow="false" diffuse="0.2 0.2 0.2" specular="0 0 0"/>
    <light type="directional" dir="0.15 0.3 0.94" castshadow="false" diffuse="0.3 0.3 0.3" specular="0 0 0"/>
    <geom name="floor_r0" mesh="floor_r0" material="mat_floor_r0" group="0"/>
    <geom name="wall_r0" mesh="wall_r0" material="mat_wall_r0" group="1"/>
    <geom name="floor_r1" mesh="floor_r1" material="mat_floor_r1" group="0"/>
    <geom name="wall_r1" mesh="wall_r1" material="mat_wall_r1" group="1"/>
    <geom name="floor_r2" mesh="floor_r2" material="mat_floor_r2" group="0"/>
    <geom name="wall_r2" mesh="wall_r2" material="mat_wall_r2" group="1"/>
    <geom name="floor_r3" mesh="floor_r3" material="mat_floor_r3" group="0"/>
    <geom name="wall_r3" mesh="wall_r3" material="mat_wall_r3" group="1"/>
    <geom name="floor_r4" mesh="floor_r4" material="mat_floor_r4" group="0"/>
    <geom name="wall_r4" mesh="wall_r4" material="mat_wall_r4" group="1"/>
    <geom name="ceiling" mesh="ceiling" material="mat_ceiling" group="1"/>
    <geom name="exterior" mesh="exterior" material="mat_exterior" group="1"/>
    <geom name="thresholds" mesh="thresholds" material="mat_thresholds" group="0"/>
    <geom name="door_frames" mesh="door_frames" material="mat_door_frames" group="1"/>
    <geom name="o0_toilet_ceramic" mesh="o0_toilet_ceramic" material="mat_o0_toilet_ceramic" group="2"/>
    <geom name="o0_toilet_seat" mesh="o0_toilet_seat" material="mat_o0_toilet_seat" group="2"/>
    <geom name="o1_sink_body" mesh="o1_sink_body" material="mat_o1_sink_body" group="2"/>
    <geom name="o1_sink_basin" mesh="o1_sink_basin" material="mat_o1_sink_basin" group="2"/>
    <geom name="o1_sink_mirror" mesh="o1_sink_mirror" material="mat_o1_sink_mirror" group="2"/>
    <geom name="o2_shower_tray" mesh="o2_shower_tray" material="mat_o2_shower_tray" group="2"/>
    <geom name="o2_shower_metal" mesh="o2_shower_metal" material="mat_o2_shower_metal" group="2"/>
    <geom name="o2_shower_glass" mesh="o2_shower_glass" material="mat_o2_shower_glass" group="2"/>
    <geom name="o3_washing_machine_body" mesh="o3_washing_machine_body" material="mat_o3_washing_machine_body" group="2"/>
    <geom name="o3_washing_machine_panel" mesh="o3_washing_machine_panel" material="mat_o3_washing_machine_panel" group="2"/>
    <geom name="o3_washing_machine_trim" mesh="o3_washing_machine_trim" material="mat_o3_washing_machine_trim" group="2"/>
    <geom name="o3_washing_machine_display" mesh="o3_washing_machine_display" material="mat_o3_washing_machine_display" group="2"/>
    <geom name="o3_washing_machine_chrome" mesh="o3_washing_machine_chrome" material="mat_o3_washing_machine_chrome" group="2"/>
    <geom name="o3_washing_machine_door0.165" mesh="o3_washing_machine_door0.165" material="mat_o3_washing_machine_door0.165" group="2"/>
    <geom name="o3_washing_machine_door0.12" mesh="o3_washing_machine_door0.12" material="mat_o3_washing_machine_door0.12" group="2"/>
    <geom name="o4_dining_table_top" mesh="o4_dining_table_top" material="mat_o4_dining_table_top" group="2"/>
    <geom name="o5_chair_frame" mesh="o5_chair_frame" material="mat_o5_chair_frame" group="2"/>
    <geom name="o6_chair_frame" mesh="o6_chair_frame" material="mat_o6_chair_frame" group="2"/>
    <geom name="o7_plant_pot" mesh="o7_plant_pot" material="mat_o7_plant_pot" group="2"/>
    <geom name="o7_plant_rim" mesh="o7_plant_rim" material="mat_o7_plant_rim" group="2"/>
    <geom name="o7_plant_soil" mesh="o7_plant_soil" material="mat_o7_plant_soil" group="2"/>
    <geom name="o7_plant_leaves0" mesh="o7_plant_leaves0" material="mat_o7_plant_leaves0" group="2"/>
    <geom name="o7_plant_leaves1" mesh="o7_plant_leaves1" material="mat_o7_plant_leaves1" group="2"/>
    <geom name="o8_sofa_base" mesh="o8_sofa_base" material="mat_o8_sofa_base" group="2"/>
    <geom name="o8_sofa_feet" mesh="o8_sofa_feet" material="mat_o8_sofa_feet" group="2"/>
    <geom name="o8_sofa_cushion" mesh="o8_sofa_cushion" material="mat_o8_sofa_cushion" group="2"/>
    <geom name="o8_sofa_pillow" mesh="o8_sofa_pillow" material="mat_o8_sofa_pillow" group="2"/>
    <geom name="o9_coffee_table_top" mesh="o9_coffee_table_top" material="mat_o9_coffee_table_top" group="2"/>
    <geom name="o10_armchair_base" mesh="o10_armchair_base" material="mat_o10_armchair_base" group="2"/>
    <geom name="o10_armchair_feet" mesh="o10_armchair_feet" material="mat_o10_armchair_feet" group="2"/>
    <geom name="o10_armchair_cushion" mesh="o10_armchair_cushion" material="mat_o10_armchair_cushion" group="2"/>
    <geom name="o10_armchair_pillow" mesh="o10_armchair_pillow" material="mat_o10_armchair_pillow" group="2"/>
    <geom name="o11_rug_rug" mesh="o11_rug_rug" material="mat_o11_rug_rug" group="3"/>
    <geom name="o11_rug_band" mesh="o11_rug_band" material="mat_o11_rug_band" group="3"/>
    <geom name="o11_rug_band2" mesh="o11_rug_band2" material="mat_o11_rug_band2" group="3"/>
    <geom name="o11_rug_medallion" mesh="o11_rug_medallion" material="mat_o11_rug_medallion" group="3"/>
    <geom name="o11_rug_medallion2" mesh="o11_rug_medallion2" material="mat_o11_rug_medallion2" group="3"/>
    <geom name="o11_rug_fringe" mesh="o11_rug_fringe" material="mat_o11_rug_fringe" group="3"/>
    <geom name="o12_picture_frame" mesh="o12_picture_frame" material="mat_o12_picture_frame" group="2"/>
    <geom name="o12_picture_canvas" mesh="o12_picture_canvas" material="mat_o12_picture_canvas" group="2"/>
    <geom name="o12_picture_paint" mesh="o12_picture_paint" material="mat_o12_picture_paint" group="2"/>
    <geom name="o13_fridge_body" mesh="o13_fridge_body" material="mat_o13_fridge_body" group="2"/>
    <geom name="o13_fridge_kick" mesh="o13_fridge_kick" material="mat_o13_fridge_kick" group="2"/>
    <geom name="o13_fridge_door" mesh="o13_fridge_door" material="mat_o13_fridge_door" group="2"/>
    <geom name="o13_fridge_handle" mesh="o13_fridge_handle" material="mat_o13_fridge_handle" group="2"/>
    <geom name="o13_fridge_gap" mesh="o13_fridge_gap" material="mat_o13_fridge_gap" group="2"/>
    <geom name="o13_fridge_dispenser" mesh="o13_fridge_dispenser" material="mat_o13_fridge_dispenser" group="2"/>
    <geom name="o13_fridge_display" mesh="o13_fridge_display" material="mat_o13_fridge_display" group="2"/>
    <geom name="o14_stove_body" mesh="o14_stove_body" material="mat_o14_stove_body" group="2"/>
    <geom name="o14_stove_top" mesh="o14_stove_top" material="mat_o14_stove_top" group="2"/>
    <geom name="o14_stove_knob" mesh="o14_stove_knob" material="mat_o14_stove_knob" group="2"/>
    <geom name="o14_stove_display" mesh="o14_stove_display" material="mat_o14_stove_display" group="2"/>
    <geom name="o14_stove_burner" mesh="o14_stove_burner" material="mat_o14_stove_burner" group="2"/>
    <geom name="o14_stove_cap" mesh="o14_stove_cap" material="mat_o14_stove_cap" group="2"/>
    <geom name="o14_stove_grate" mesh="o14_stove_grate" material="mat_o14_stove_grate" group="2"/>
    <geom name="o14_stove_door" mesh="o14_stove_door" material="mat_o14_stove_door" group="2"/>
    <geom name="o14_stove_window" mesh="o14_stove_window" material="mat_o14_stove_window" group="2"/>
    <geom name="o14_stove_handle" mesh="o14_stove_handle" material="mat_o14_stove_handle" group="2"/>
    <geom name="o14_stove_trim" mesh="o14_stove_trim" material="mat_o14_stove_trim" group="2"/>
    <geom name="o15_sink_body" mesh="o15_sink_body" material="mat_o15_sink_body" group="2"/>
    <geom name="o15_sink_top" mesh="o15_sink_top" material="mat_o15_sink_top" group="2"/>
    <geom name="o15_sink_basin" mesh="o15_sink_basin" material="mat_o15_sink_basin" group="2"/>
    <geom name="o16_bed_frame" mesh="o16_bed_frame" material="mat_o16_bed_frame" group="2"/>
    <geom name="o16_bed_post" mesh="o16_bed_post" material="mat_o16_bed_post" group="2"/>
    <geom name="o16_bed_sheet" mesh="o16_bed_sheet" material="mat_o16_bed_sheet" group="2"/>
    <geom name="o16_bed_duvet" mesh="o16_bed_duvet" material="mat_o16_bed_duvet" group="2"/>
    <geom name="o16_bed_fold" mesh="o16_bed_fold" material="mat_o16_bed_fold" group="2"/>
    <geom name="o16_bed_patch3" mesh="o16_bed_patch3" material="mat_o16_bed_patch3" group="2"/>
    <geom name="o16_bed_patch2" mesh="o16_bed_patch2" material="mat_o16_bed_patch2" group="2"/>
    <geom name="o16_bed_patch1" mesh="o16_bed_patch1" material="mat_o16_bed_patch1" group="2"/>
    <geom name="o16_bed_patch0" mesh="o16_bed_patch0" material="mat_o16_bed_patch0" group="2"/>
    <geom name="o16_bed_pillow" mesh="o16_bed_pillow" material="mat_o16_bed_pillow" group="2"/>
    <geom name="o17_wardrobe_body" mesh="o17_wardrobe_body" material="mat_o17_wardrobe_body" group="2"/>
    <geom name="o17_wardrobe_trim" mesh="o17_wardrobe_trim" material="mat_o17_wardrobe_trim" group="2"/>
    <geom name="o17_wardrobe_door" mesh="o17_wardrobe_door" material="mat_o17_wardrobe_door" group="2"/>
    <geom name="o17_wardrobe_panel" mesh="o17_wardrobe_panel" material="mat_o17_wardrobe_panel" group="2"/>
    <geom name="o17_wardrobe_metal" mesh="o17_wardrobe_metal" material="mat_o17_wardrobe_metal" group="2"/>
    <geom name="o18_rug_rug" mesh="o18_rug_rug" material="mat_o18_rug_rug" group="3"/>
    <geom name="o18_rug_band" mesh="o18_rug_band" material="mat_o18_rug_band" group="3"/>
    <geom name="o18_rug_band2" mesh="o18_rug_band2" material="mat_o18_rug_band2" group="3"/>
    <geom name="o18_rug_medallion" mesh="o18_rug_medallion" material="mat_o18_rug_medallion" group="3"/>
    <geom name="o18_rug_medallion2" mesh="o18_rug_medallion2" material="mat_o18_rug_medallion2" group="3"/>
    <geom name="o18_rug_fringe" mesh="o18_rug_fringe" material="mat_o18_rug_fringe" group="3"/>
  </worldbody>
</mujoco>
