<mujoco model="tiny01">
  <compiler meshdir="meshes" texturedir="textures" angle="degree"/>
  <visual>
    <global offwidth="1024" offheight="1024" fovy="60"/>
    <quality offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.38 0.38 0.38" specular="0.05 0.05 0.05"/>
    <map znear="0.002" zfar="10"/>
  </visual>
  <statistic center="4.15 3.025 1.275" extent="5.135"/>
  <default>
    <geom type="mesh" contype="0" conaffinity="0"/>
    <mesh inertia="shell"/>
  </default>
  <asset>
    <texture name="tex_floor_r0" type="2d" file="floor_r0.png"/>
    <texture name="tex_floor_r1" type="2d" file="floor_r1.png"/>
    <texture name="tex_floor_r2" type="2d" file="floor_r2.png"/>
    <texture name="tex_floor_r3" type="2d" file="floor_r3.png"/>
    <texture name="tex_wall_r0" type="2d" file="wall_r0.png"/>
    <material name="mat_floor_r0" texture="tex_floor_r0" rgba="1 1 1 1" specular="0.4" shininess="0.6"/>
    <material name="mat_wall_r0" texture="tex_wall_r0" rgba="1 1 1 1" specular="0.4" shininess="0.6"/>
    <material name="mat_floor_r1" texture="tex_floor_r1" rgba="1 1 1 1" specular="0.2" shininess="0.3"/>
    <material name="mat_wall_r1" rgba="0.6244 0.6988 0.8283 1" specular="0.1" shininess="0.2"/>
    <material name="mat_floor_r2" texture="tex_floor_r2" rgba="1 1 1 1" specular="0.3" shininess="0.4"/>
    <material name="mat_wall_r2" rgba="0.8692 0.8472 0.8066 1" specular="0.1" shininess="0.2"/>
    <material name="mat_floor_r3" texture="tex_floor_r3" rgba="1 1 1 1" specular="0.2" shininess="0.3"/>
    <material name="mat_wall_r3" rgba="0.8661 0.7875 0.7077 1" specular="0.1" shininess="0.2"/>
    <material name="mat_ceiling" rgba="0.95 0.95 0.94 1" specular="0.1" shininess="0.2"/>
    <material name="mat_exterior" rgba="0.85 0.84 0.8 1" specular="0.1" shininess="0.2"/>
    <material name="mat_thresholds" rgba="0.55 0.42 0.3 1" specular="0.1" shininess="0.2"/>
    <material name="mat_door_frames" rgba="0.96 0.95 0.92 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_toilet_ceramic" rgba="0.96 0.96 0.96 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_toilet_seat" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_sink_body" rgba="0.25 0.18 0.14 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_sink_basin" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_sink_mirror" rgba="0.75 0.82 0.85 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_bed_frame" rgba="0.82 0.72 0.58 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_bed_post" rgba="0.3 0.2 0.13 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_bed_sheet" rgba="0.93 0.93 0.91 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_bed_duvet" rgba="0.45 0.5 0.58 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_bed_fold" rgba="0.6075 0.675 0.783 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_bed_pillow" rgba="0.93 0.93 0.91 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o3_nightstand_body" rgba="0.25 0.18 0.14 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o3_nightstand_trim" rgba="0.175 0.126 0.098 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o4_picture_frame" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o4_picture_canvas" rgba="0.92 0.9 0.84 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o4_picture_paint" rgba="0.45 0.5 0.58 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o5_fridge_body" rgba="0.8184 0.8184 0.8008 1" specular="0.6" shininess="0.6"/>
    <material name="mat_o5_fridge_kick" rgba="0.05 0.05 0.05 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o5_fridge_door" rgba="0.93 0.93 0.91 1" specular="0.6" shininess="0.6"/>
    <material name="mat_o5_fridge_handle" rgba="0.85 0.85 0.87 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o5_fridge_gap" rgba="0.04 0.04 0.04 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o5_fridge_note" rgba="0.95 0.9 0.4 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o6_stove_body" rgba="0.74 0.75 0.77 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o6_stove_top" rgba="0.06 0.06 0.07 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o6_stove_knob" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o6_stove_display" rgba="0.1 0.25 0.3 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o6_stove_burner" rgba="0.3 0.3 0.32 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o6_stove_cap" rgba="0.5 0.5 0.52 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o6_stove_grate" rgba="0.12 0.12 0.13 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o6_stove_door" rgba="0.703 0.7125 0.7315 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o6_stove_window" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o6_stove_handle" rgba="0.74 0.75 0.77 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o6_stove_trim" rgba="0.592 0.6 0.616 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o7_sink_body" rgba="0.7 0.55 0.38 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o7_sink_top" rgba="0.85 0.82 0.78 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o7_sink_basin" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o8_counter_body" rgba="0.93 0.93 0.91 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o8_counter_top" rgba="0.45 0.42 0.4 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o8_counter_trim" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o9_washing_machine_body" rgba="0.82 0.83 0.85 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o9_washing_machine_panel" rgba="0.738 0.747 0.765 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o9_washing_machine_trim" rgba="0.615 0.6225 0.6375 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o9_washing_machine_display" rgba="0.1 0.2 0.25 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o9_washing_machine_chrome" rgba="0.74 0.75 0.77 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o9_washing_machine_door0.165" rgba="0.2 0.24 0.28 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o9_washing_machine_door0.12" rgba="0.42 0.5 0.56 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o10_sofa_base" rgba="0.8 0.62 0.3 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o10_sofa_feet" rgba="0.55 0.38 0.24 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o10_sofa_cushion" rgba="0.944 0.7316 0.354 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o10_sofa_pillow" rgba="0.62 0.3 0.28 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o11_tv_stand_body" rgba="0.492 0.432 0.348 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o11_tv_stand_door" rgba="0.902 0.792 0.638 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o11_tv_stand_metal" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o11_tv_stand_trim" rgba="0.15 0.15 0.17 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o11_tv_stand_tv" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o11_tv_stand_screen" rgba="0.9 0.55 0.3 1" specular="0.1" shininess="0.2" emission="0.6"/>
    <material name="mat_o11_tv_stand_screen_lo" rgba="0.2 0.35 0.6 1" specular="0.1" shininess="0.2" emission="0.6"/>
    <material name="mat_o11_tv_stand_screen_fg" rgba="0.8 0.62 0.3 1" specular="0.1" shininess="0.2" emission="0.6"/>
    <material name="mat_o12_armchair_base" rgba="0.8 0.62 0.3 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o12_armchair_feet" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o12_armchair_cushion" rgba="0.944 0.7316 0.354 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o12_armchair_pillow" rgba="0.93 0.93 0.91 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o13_bookshelf_frame" rgba="0.82 0.72 0.58 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o13_bookshelf_book0" rgba="0.62 0.15 0.12 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o13_bookshelf_book2" rgba="0.85 0.7 0.25 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o13_bookshelf_book3" rgba="0.2 0.45 0.3 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o13_bookshelf_book1" rgba="0.15 0.3 0.55 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o13_bookshelf_trim" rgba="0.738 0.648 0.522 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o14_plant_pot" rgba="0.96 0.96 0.96 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o14_plant_rim" rgba="0.62 0.32 0.2 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o14_plant_soil" rgba="0.25 0.17 0.11 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o14_plant_leaves0" rgba="0.16 0.38 0.24 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o14_plant_leaves1" rgba="0.375 0.6875 0.275 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o15_lamp_metal" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o15_lamp_shade" rgba="0.97 0.92 0.78 1" specular="0.1" shininess="0.2" emission="0.5"/>
    <material name="mat_o15_lamp_bulb" rgba="1 0.95 0.8 1" specular="0.1" shininess="0.2" emission="0.8"/>
    <material name="mat_o16_picture_frame" rgba="0.55 0.38 0.24 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o16_picture_canvas" rgba="0.92 0.9 0.84 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o16_picture_paint" rgba="0.16 0.38 0.24 1" specular="0.1" shininess="0.2"/>
    <mesh name="floor_r0" file="floor_r0.obj"/>
    <mesh name="wall_r0" file="wall_r0.obj"/>
    <mesh name="floor_r1" file="floor_r1.obj"/>
    <mesh name="wall_r1" file="wall_r1.obj"/>
    <mesh name="floor_r2" file="floor_r2.obj"/>
    <mesh name="wall_r2" file="wall_r2.obj"/>
    <mesh name="floor_r3" file="floor_r3.obj"/>
    <mesh name="wall_r3" file="wall_r3.obj"/>
    <mesh name="ceiling" file="ceiling.obj"/>
    <mesh name="exterior" file="exterior.obj"/>
    <mesh name="thresholds" file="thresholds.obj"/>
    <mesh name="door_frames" file="door_frames.obj"/>
    <mesh name="o0_toilet_ceramic" file="o0_toilet_ceramic.obj"/>
    <mesh name="o0_toilet_seat" file="o0_toilet_seat.obj"/>
    <mesh name="o1_sink_body" file="o1_sink_body.obj"/>
    <mesh name="o1_sink_basin" file="o1_sink_basin.obj"/>
    <mesh name="o1_sink_mirror" file="o1_sink_mirror.obj"/>
    <mesh name="o2_bed_frame" file="o2_bed_frame.obj"/>
    <mesh name="o2_bed_post" file="o2_bed_post.obj"/>
    <mesh name="o2_bed_sheet" file="o2_bed_sheet.obj"/>
    <mesh name="o2_bed_duvet" file="o2_bed_duvet.obj"/>
    <mesh name="o2_bed_fold" file="o2_bed_fold.obj"/>
    <mesh name="o2_bed_pillow" file="o2_bed_pillow.obj"/>
    <mesh name="o3_nightstand_body" file="o3_nightstand_body.obj"/>
    <mesh name="o3_nightstand_trim" file="o3_nightstand_trim.obj"/>
    <mesh name="o4_picture_frame" file="o4_picture_frame.obj"/>
    <mesh name="o4_picture_canvas" file="o4_picture_canvas.obj"/>
    <mesh name="o4_picture_paint" file="o4_picture_paint.obj"/>
    <mesh name="o5_fridge_body" file="o5_fridge_body.obj"/>
    <mesh name="o5_fridge_kick" file="o5_fridge_kick.obj"/>
    <mesh name="o5_fridge_door" file="o5_fridge_door.obj"/>
    <mesh name="o5_fridge_handle" file="o5_fridge_handle.obj"/>
    <mesh name="o5_fridge_gap" file="o5_fridge_gap.obj"/>
    <mesh name="o5_fridge_note" file="o5_fridge_note.obj"/>
    <mesh name="o6_stove_body" file="o6_stove_body.obj"/>
    <mesh name="o6_stove_top" file="o6_stove_top.obj"/>
    <mesh name="o6_stove_knob" file="o6_stove_knob.obj"/>
    <mesh name="o6_stove_display" file="o6_stove_display.obj"/>
    <mesh name="o6_stove_burner" file="o6_stove_burner.obj"/>
    <mesh name="o6_stove_cap" file="o6_stove_cap.obj"/>
    <mesh name="o6_stove_grate" file="o6_stove_grate.obj"/>
    <mesh name="o6_stove_door" file="o6_stove_door.obj"/>
    <mesh name="o6_stove_window" file="o6_stove_window.obj"/>
    <mesh name="o6_stove_handle" file="o6_stove_handle.obj"/>
    <mesh name="o6_stove_trim" file="o6_stove_trim.obj"/>
    <mesh name="o7_sink_body" file="o7_sink_body.obj"/>
    <mesh name="o7_sink_top" file="o7_sink_top.obj"/>
    <mesh name="o7_sink_basin" file="o7_sink_basin.obj"/>
    <mesh name="o8_counter_body" file="o8_counter_body.obj"/>
    <mesh name="o8_counter_top" file="o8_counter_top.obj"/>
    <mesh name="o8_counter_trim" file="o8_counter_trim.obj"/>
    <mesh name="o9_washing_machine_body" file="o9_washing_machine_body.obj"/>
    <mesh name="o9_washing_machine_panel" file="o9_washing_machine_panel.obj"/>
    <mesh name="o9_washing_machine_trim" file="o9_washing_machine_trim.obj"/>
    <mesh name="o9_washing_machine_display" file="o9_washing_machine_display.obj"/>
    <mesh name="o9_washing_machine_chrome" file="o9_washing_machine_chrome.obj"/>
    <mesh name="o9_washing_machine_door0.165" file="o9_washing_machine_door0.165.obj"/>
    <mesh name="o9_washing_machine_door0.12" file="o9_washing_machine_door0.12.obj"/>
    <mesh name="o10_sofa_base" file="o10_sofa_base.obj"/>
    <mesh name="o10_sofa_feet" file="o10_sofa_feet.obj"/>
    <mesh name="o10_sofa_cushion" file="o10_sofa_cushion.obj"/>
    <mesh name="o10_sofa_pillow" file="o10_sofa_pillow.obj"/>
    <mesh name="o11_tv_stand_body" file="o11_tv_stand_body.obj"/>
    <mesh name="o11_tv_stand_door" file="o11_tv_stand_door.obj"/>
    <mesh name="o11_tv_stand_metal" file="o11_tv_stand_metal.obj"/>
    <mesh name="o11_tv_stand_trim" file="o11_tv_stand_trim.obj"/>
    <mesh name="o11_tv_stand_tv" file="o11_tv_stand_tv.obj"/>
    <mesh name="o11_tv_stand_screen" file="o11_tv_stand_screen.obj"/>
    <mesh name="o11_tv_stand_screen_lo" file="o11_tv_stand_screen_lo.obj"/>
    <mesh name="o11_tv_stand_screen_fg" file="o11_tv_stand_screen_fg.obj"/>
    <mesh name="o12_armchair_base" file="o12_armchair_base.obj"/>
    <mesh name="o12_armchair_feet" file="o12_armchair_feet.obj"/>
    <mesh name="o12_armchair_cushion" file="o12_armchair_cushion.obj"/>
    <mesh name="o12_armchair_pillow" file="o12_armchair_pillow.obj"/>
    <mesh name="o13_bookshelf_frame" file="o13_bookshelf_frame.obj"/>
    <mesh name="o13_bookshelf_book0" file="o13_bookshelf_book0.obj"/>
    <mesh name="o13_bookshelf_book2" file="o13_bookshelf_book2.obj"/>
    <mesh name="o13_bookshelf_book3" file="o13_bookshelf_book3.obj"/>
    <mesh name="o13_bookshelf_book1" file="o13_bookshelf_book1.obj"/>
    <mesh name="o13_bookshelf_trim" file="o13_bookshelf_trim.obj"/>
    <mesh name="o14_plant_pot" file="o14_plant_pot.obj"/>
    <mesh name="o14_plant_rim" file="o14_plant_rim.obj"/>
    <mesh name="o14_plant_soil" file="o14_plant_soil.obj"/>
    <mesh name="o14_plant_leaves0" file="o14_plant_leaves0.obj"/>
    <mesh name="o14_plant_leaves1" file="o14_plant_leaves1.obj"/>
    <mesh name="o15_lamp_metal" file="o15_lamp_metal.obj"/>
    <mesh name="o15_lamp_shade" file="o15_lamp_shade.obj"/>
    <mesh name="o15_lamp_bulb" file="o15_lamp_bulb.obj"/>
    <mesh name="o16_picture_frame" file="o16_picture_frame.obj"/>
    <mesh name="o16_picture_canvas" file="o16_picture_canvas.obj"/>
    <mesh name="o16_picture_paint" file="o16_picture_paint.obj"/>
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
    <geom name="ceiling" mesh="ceiling" material="mat_ceiling" group="1"/>
    <geom name="exterior" mesh="exterior" material="mat_exterior" group="1"/>
    <geom name="thresholds" mesh="thresholds" material="mat_thresholds" group="0"/>
    <geom name="door_frames" mesh="door_frames" material="mat_door_frames" group="1"/>
    <geom name="o0_toilet_ceramic" mesh="o0_toilet_ceramic" material="mat_o0_toilet_ceramic" group="2"/>
    <geom name="o0_toilet_seat" mesh="o0_toilet_seat" material="mat_o0_toilet_seat" group="2"/>
    <geom name="o1_sink_body" mesh="o1_sink_body" material="mat_o1_sink_body" group="2"/>
    <geom name="o1_sink_basin" mesh="o1_sink_basin" material="mat_o1_sink_basin" group="2"/>
    <geom name="o1_sink_mirror" mesh="o1_sink_mirror" material="mat_o1_sink_mirror" group="2"/>
    <geom name="o2_bed_frame" mesh="o2_bed_frame" material="mat_o2_bed_frame" group="2"/>
    <geom name="o2_bed_post" mesh="o2_bed_post" material="mat_o2_bed_post" group="2"/>
    <geom name="o2_bed_sheet" mesh="o2_bed_sheet" material="mat_o2_bed_sheet" group="2"/>
    <geom name="o2_bed_duvet" mesh="o2_bed_duvet" material="mat_o2_bed_duvet" group="2"/>
    <geom name="o2_bed_fold" mesh="o2_bed_fold" material="mat_o2_bed_fold" group="2"/>
    <geom name="o2_bed_pillow" mesh="o2_bed_pillow" material="mat_o2_bed_pillow" group="2"/>
    <geom name="o3_nightstand_body" mesh="o3_nightstand_body" material="mat_o3_nightstand_body" group="2"/>
    <geom name="o3_nightstand_trim" mesh="o3_nightstand_trim" material="mat_o3_nightstand_trim" group="2"/>
    <geom name="o4_picture_frame" mesh="o4_picture_frame" material="mat_o4_picture_frame" group="2"/>
    <geom name="o4_picture_canvas" mesh="o4_picture_canvas" material="mat_o4_picture_canvas" group="2"/>
    <geom name="o4_picture_paint" mesh="o4_picture_paint" material="mat_o4_picture_paint" group="2"/>
    <geom name="o5_fridge_body" mesh="o5_fridge_body" material="mat_o5_fridge_body" group="2"/>
    <geom name="o5_fridge_kick" mesh="o5_fridge_kick" material="mat_o5_fridge_kick" group="2"/>
    <geom name="o5_fridge_door" mesh="o5_fridge_door" material="mat_o5_fridge_door" group="2"/>
    <geom name="o5_fridge_handle" mesh="o5_fridge_handle" material="mat_o5_fridge_handle" group="2"/>
    <geom name="o5_fridge_gap" mesh="o5_fridge_gap" material="mat_o5_fridge_gap" group="2"/>
    <geom name="o5_fridge_note" mesh="o5_fridge_note" material="mat_o5_fridge_note" group="2"/>
    <geom name="o6_stove_body" mesh="o6_stove_body" material="mat_o6_stove_body" group="2"/>
    <geom name="o6_stove_top" mesh="o6_stove_top" material="mat_o6_stove_top" group="2"/>
    <geom name="o6_stove_knob" mesh="o6_stove_knob" material="mat_o6_stove_knob" group="2"/>
    <geom name="o6_stove_display" mesh="o6_stove_display" material="mat_o6_stove_display" group="2"/>
    <geom name="o6_stove_burner" mesh="o6_stove_burner" material="mat_o6_stove_burner" group="2"/>
    <geom name="o6_stove_cap" mesh="o6_stove_cap" material="mat_o6_stove_cap" group="2"/>
    <geom name="o6_stove_grate" mesh="o6_stove_grate" material="mat_o6_stove_grate" group="2"/>
    <geom name="o6_stove_door" mesh="o6_stove_door" material="mat_o6_stove_door" group="2"/>
    <geom name="o6_stove_window" mesh="o6_stove_window" material="mat_o6_stove_window" group="2"/>
    <geom name="o6_stove_handle" mesh="o6_stove_handle" material="mat_o6_stove_handle" group="2"/>
    <geom name="o6_stove_trim" mesh="o6_stove_trim" material="mat_o6_stove_trim" group="2"/>
    <geom name="o7_sink_body" mesh="o7_sink_body" material="mat_o7_sink_body" group="2"/>
    <geom name="o7_sink_top" mesh="o7_sink_top" material="mat_o7_sink_top" group="2"/>
    <geom name="o7_sink_basin" mesh="o7_sink_basin" material="mat_o7_sink_basin" group="2"/>
    <geom name="o8_counter_body" mesh="o8_counter_body" material="mat_o8_counter_body" group="2"/>
    <geom name="o8_counter_top" mesh="o8_counter_top" material="mat_o8_counter_top" group="2"/>
    <geom name="o8_counter_trim" mesh="o8_counter_trim" material="mat_o8_counter_trim" group="2"/>
    <geom name="o9_washing_machine_body" mesh="o9_washing_machine_body" material="mat_o9_washing_machine_body" group="2"/>
    <geom name="o9_washing_machine_panel" mesh="o9_washing_machine_panel" material="mat_o9_washing_machine_panel" group="2"/>
    <geom name="o9_washing_machine_trim" mesh="o9_washing_machine_trim" material="mat_o9_washing_machine_trim" group="2"/>
    <geom name="o9_washing_machine_display" mesh="o9_washing_machine_display" material="mat_o9_washing_machine_display" group="2"/>
    <geom name="o9_washing_machine_chrome" mesh="o9_washing_machine_chrome" material="mat_o9_washing_machine_chrome" group="2"/>
    <geom name="o9_washing_machine_door0.165" mesh="o9_washing_machine_door0.165" material="mat_o9_washing_machine_door0.165" group="2"/>
    <geom name="o9_washing_machine_door0.12" mesh="o9_washing_machine_door0.12" material="mat_o9_washing_machine_door0.12" group="2"/>
    <geom name="o10_sofa_base" mesh="o10_sofa_base" material="mat_o10_sofa_base" group="2"/>
    <geom name="o10_sofa_feet" mesh="o10_sofa_feet" material="mat_o10_sofa_feet" group="2"/>
    <geom name="o10_sofa_cushion" mesh="o10_sofa_cushion" material="mat_o10_sofa_cushion" group="2"/>
    <geom name="o10_sofa_pillow" mesh="o10_sofa_pillow" material="mat_o10_sofa_pillow" group="2"/>
    <geom name="o11_tv_stand_body" mesh="o11_tv_stand_body" material="mat_o11_tv_stand_body" group="2"/>
    <geom name="o11_tv_stand_door" mesh="o11_tv_stand_door" material="mat_o11_tv_stand_door" group="2"/>
    <geom name="o11_tv_stand_metal" mesh="o11_tv_stand_metal" material="mat_o11_tv_stand_metal" group="2"/>
    <geom name="o11_tv_stand_trim" mesh="o11_tv_stand_trim" material="mat_o11_tv_stand_trim" group="2"/>
    <geom name="o11_tv_stand_tv" mesh="o11_tv_stand_tv" material="mat_o11_tv_stand_tv" group="2"/>
    <geom name="o11_tv_stand_screen" mesh="o11_tv_stand_screen" material="mat_o11_tv_stand_screen" group="2"/>
    <geom name="o11_tv_stand_screen_lo" mesh="o11_tv_stand_screen_lo" material="mat_o11_tv_stand_screen_lo" group="2"/>
    <geom name="o11_tv_stand_screen_fg" mesh="o11_tv_stand_screen_fg" material="mat_o11_tv_stand_screen_fg" group="2"/>
    <geom name="o12_armchair_base" mesh="o12_armchair_base" material="mat_o12_armchair_base" group="2"/>
    <geom name="o12_armchair_feet" mesh="o12_armchair_feet" material="mat_o12_armchair_feet" group="2"/>
    <geom name="o12_armchair_cushion" mesh="o12_armchair_cushion" material="mat_o12_armchair_cushion" group="2"/>
    <geom name="o12_armchair_pillow" mesh="o12_armchair_pillow" material="mat_o12_armchair_pillow" group="2"/>
    <geom name="o13_bookshelf_frame" mesh="o13_bookshelf_frame" material="mat_o13_bookshelf_frame" group="2"/>
    <geom name="o13_bookshelf_book0" mesh="o13_bookshelf_book0" material="mat_o13_bookshelf_book0" group="2"/>
    <geom name="o13_bookshelf_book2" mesh="o13_bookshelf_book2" material="mat_o13_bookshelf_book2" group="2"/>
    <geom name="o13_bookshelf_book3" mesh="o13_bookshelf_book3" material="mat_o13_bookshelf_book3" group="2"/>
    <geom name="o13_bookshelf_book1" mesh="o13_bookshelf_book1" material="mat_o13_bookshelf_book1" group="2"/>
    <geom name="o13_bookshelf_trim" mesh="o13_bookshelf_trim" material="mat_o13_bookshelf_trim" group="2"/>
    <geom name="o14_plant_pot" mesh="o14_plant_pot" material="mat_o14_plant_pot" group="2"/>
    <geom name="o14_plant_rim" mesh="o14_plant_rim" material="mat_o14_plant_rim" group="2"/>
    <geom name="o14_plant_soil" mesh="o14_plant_soil" material="mat_o14_plant_soil" group="2"/>
    <geom name="o14_plant_leaves0" mesh="o14_plant_leaves0" material="mat_o14_plant_leaves0" group="2"/>
    <geom name="o14_plant_leaves1" mesh="o14_plant_leaves1" material="mat_o14_plant_leaves1" group="2"/>
    <geom name="o15_lamp_metal" mesh="o15_lamp_metal" material="mat_o15_lamp_metal" group="2"/>
    <geom name="o15_lamp_shade" mesh="o15_lamp_shade" material="mat_o15_lamp_shade" group="2"/>
    <geom name="o15_lamp_bulb" mesh="o15_lamp_bulb" material="mat_o15_lamp_bulb" group="2"/>
    <geom name="o16_picture_frame" mesh="o16_picture_frame" material="mat_o16_picture_frame" group="2"/>
    <geom name="o16_picture_canvas" mesh="o16_picture_canvas" material="mat_o16_picture_canvas" group="2"/>
    <geom name="o16_picture_paint" mesh="o16_picture_paint" material="mat_o16_picture_paint" group="2"/>
  </worldbody>
</mujoco>
