<mujoco model="tiny03">
  <compiler meshdir="meshes" texturedir="textures" angle="degree"/>
  <visual>
    <global offwidth="1024" offheight="1024" fovy="60"/>
    <quality offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.38 0.38 0.38" specular="0.05 0.05 0.05"/>
    <map znear="0.002" zfar="10"/>
  </visual>
  <statistic center="3.925 3.85 1.425" extent="5.498"/>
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
    <texture name="tex_wall_r4" type="2d" file="wall_r4.png"/>
    <material name="mat_floor_r0" texture="tex_floor_r0" rgba="1 1 1 1" specular="0" shininess="0"/>
    <material name="mat_wall_r0" rgba="0.6061 0.7351 0.8464 1" specular="0.1" shininess="0.2"/>
    <material name="mat_floor_r1" texture="tex_floor_r1" rgba="1 1 1 1" specular="0.2" shininess="0.3"/>
    <material name="mat_wall_r1" rgba="0.6764 0.7027 0.8069 1" specular="0.1" shininess="0.2"/>
    <material name="mat_floor_r2" texture="tex_floor_r2" rgba="1 1 1 1" specular="0.2" shininess="0.3"/>
    <material name="mat_wall_r2" rgba="0.8302 0.7499 0.6214 1" specular="0.1" shininess="0.2"/>
    <material name="mat_floor_r3" texture="tex_floor_r3" rgba="1 1 1 1" specular="0.3" shininess="0.5"/>
    <material name="mat_wall_r3" rgba="0.8893 0.8736 0.8475 1" specular="0.1" shininess="0.2"/>
    <material name="mat_floor_r4" texture="tex_floor_r4" rgba="1 1 1 1" specular="0.4" shininess="0.6"/>
    <material name="mat_wall_r4" texture="tex_wall_r4" rgba="1 1 1 1" specular="0.4" shininess="0.6"/>
    <material name="mat_ceiling" rgba="0.95 0.95 0.94 1" specular="0.1" shininess="0.2"/>
    <material name="mat_exterior" rgba="0.85 0.84 0.8 1" specular="0.1" shininess="0.2"/>
    <material name="mat_thresholds" rgba="0.55 0.42 0.3 1" specular="0.1" shininess="0.2"/>
    <material name="mat_door_frames" rgba="0.96 0.95 0.92 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_bed_frame" rgba="0.7 0.55 0.38 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_bed_post" rgba="0.36 0.24 0.16 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_bed_sheet" rgba="0.93 0.93 0.91 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_bed_duvet" rgba="0.35 0.45 0.35 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_bed_fold" rgba="0.4725 0.6075 0.4725 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_bed_pillow" rgba="0.93 0.93 0.91 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_wardrobe_body" rgba="0.306 0.204 0.136 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_wardrobe_trim" rgba="0.216 0.144 0.096 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_wardrobe_door" rgba="0.3888 0.2592 0.1728 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_wardrobe_panel" rgba="0.3312 0.2208 0.1472 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_wardrobe_metal" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_bed_frame" rgba="0.82 0.72 0.58 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_bed_sheet" rgba="0.93 0.93 0.91 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_bed_duvet" rgba="0.62 0.3 0.28 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_bed_fold" rgba="0.837 0.405 0.378 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_bed_patch3" rgba="0.62 0.3 0.28 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_bed_patch0" rgba="0.806 0.39 0.364 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_bed_patch1" rgba="0.8 0.62 0.3 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_bed_patch2" rgba="0.93 0.93 0.91 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_bed_pillow" rgba="0.93 0.93 0.91 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o3_wardrobe_body" rgba="0.4675 0.323 0.204 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o3_wardrobe_trim" rgba="0.33 0.228 0.144 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o3_wardrobe_door" rgba="0.594 0.4104 0.2592 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o3_wardrobe_panel" rgba="0.506 0.3496 0.2208 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o3_wardrobe_metal" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o4_rug_rug" rgba="0.35 0.45 0.35 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o4_rug_band" rgba="0.85 0.8 0.72 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o4_rug_band2" rgba="0.8 0.62 0.3 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o4_rug_medallion" rgba="0.85 0.8 0.72 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o4_rug_medallion2" rgba="0.35 0.45 0.35 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o4_rug_fringe" rgba="0.85 0.8 0.72 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o5_lamp_metal" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o5_lamp_shade" rgba="0.95 0.9 0.85 1" specular="0.1" shininess="0.2" emission="0.5"/>
    <material name="mat_o5_lamp_bulb" rgba="1 0.95 0.8 1" specular="0.1" shininess="0.2" emission="0.8"/>
    <material name="mat_o6_picture_frame" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o6_picture_canvas" rgba="0.55 0.7 0.85 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o6_picture_paint" rgba="0.8 0.62 0.3 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o7_sofa_base" rgba="0.28 0.3 0.36 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o7_sofa_feet" rgba="0.55 0.38 0.24 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o7_sofa_cushion" rgba="0.3304 0.354 0.4248 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o7_sofa_pillow" rgba="0.35 0.45 0.35 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o8_coffee_table_top" rgba="0.36 0.24 0.16 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o9_rug_rug" rgba="0.7 0.65 0.55 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o9_rug_band" rgba="0.9 0.85 0.7 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o9_rug_band2" rgba="0.28 0.3 0.36 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o9_rug_medallion" rgba="0.9 0.85 0.7 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o9_rug_medallion2" rgba="0.7 0.65 0.55 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o9_rug_fringe" rgba="0.9 0.85 0.7 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o10_picture_frame" rgba="0.36 0.24 0.16 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o10_picture_canvas" rgba="0.92 0.9 0.84 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o10_picture_paint" rgba="0.62 0.3 0.28 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o11_fridge_body" rgba="0.8184 0.8184 0.8008 1" specular="0.6" shininess="0.6"/>
    <material name="mat_o11_fridge_kick" rgba="0.05 0.05 0.05 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o11_fridge_door" rgba="0.93 0.93 0.91 1" specular="0.6" shininess="0.6"/>
    <material name="mat_o11_fridge_handle" rgba="0.85 0.85 0.87 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o11_fridge_gap" rgba="0.04 0.04 0.04 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o11_fridge_note" rgba="0.95 0.9 0.4 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o12_stove_body" rgba="0.74 0.75 0.77 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o12_stove_top" rgba="0.06 0.06 0.07 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o12_stove_knob" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o12_stove_display" rgba="0.1 0.25 0.3 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o12_stove_burner" rgba="0.3 0.3 0.32 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o12_stove_cap" rgba="0.5 0.5 0.52 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o12_stove_grate" rgba="0.12 0.12 0.13 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o12_stove_door" rgba="0.703 0.7125 0.7315 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o12_stove_window" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o12_stove_handle" rgba="0.74 0.75 0.77 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o12_stove_trim" rgba="0.592 0.6 0.616 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o13_sink_body" rgba="0.93 0.93 0.91 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o13_sink_top" rgba="0.85 0.82 0.78 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o13_sink_basin" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o14_toilet_ceramic" rgba="0.96 0.96 0.96 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o14_toilet_seat" rgba="0.96 0.96 0.96 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o15_sink_body" rgba="0.82 0.72 0.58 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o15_sink_basin" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o15_sink_mirror" rgba="0.75 0.82 0.85 1" specular="0.1" shininess="0.2"/>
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
    <mesh name="o0_bed_frame" file="o0_bed_frame.obj"/>
    <mesh name="o0_bed_post" file="o0_bed_post.obj"/>
    <mesh name="o0_bed_sheet" file="o0_bed_sheet.obj"/>
    <mesh name="o0_bed_duvet" file="o0_bed_duvet.obj"/>
    <mesh name="o0_bed_fold" file="o0_bed_fold.obj"/>
    <mesh name="o0_bed_pillow" file="o0_bed_pillow.obj"/>
    <mesh name="o1_wardrobe_body" file="o1_wardrobe_body.obj"/>
    <mesh name="o1_wardrobe_trim" file="o1_wardrobe_trim.obj"/>
    <mesh name="o1_wardrobe_door" file="o1_wardrobe_door.obj"/>
    <mesh name="o1_wardrobe_panel" file="o1_wardrobe_panel.obj"/>
    <mesh name="o1_wardrobe_metal" file="o1_wardrobe_metal.obj"/>
    <mesh name="o2_bed_frame" file="o2_bed_frame.obj"/>
    <mesh name="o2_bed_sheet" file="o2_bed_sheet.obj"/>
    <mesh name="o2_bed_duvet" file="o2_bed_duvet.obj"/>
    <mesh name="o2_bed_fold" file="o2_bed_fold.obj"/>
    <mesh name="o2_bed_patch3" file="o2_bed_patch3.obj"/>
    <mesh name="o2_bed_patch0" file="o2_bed_patch0.obj"/>
    <mesh name="o2_bed_patch1" file="o2_bed_patch1.obj"/>
    <mesh name="o2_bed_patch2" file="o2_bed_patch2.obj"/>
    <mesh name="o2_bed_pillow" file="o2_bed_pillow.obj"/>
    <mesh name="o3_wardrobe_body" file="o3_wardrobe_body.obj"/>
    <mesh name="o3_wardrobe_trim" file="o3_wardrobe_trim.obj"/>
    <mesh name="o3_wardrobe_door" file="o3_wardrobe_door.obj"/>
    <mesh name="o3_wardrobe_panel" file="o3_wardrobe_panel.obj"/>
    <mesh name="o3_wardrobe_metal" file="o3_wardrobe_metal.obj"/>
    <mesh name="o4_rug_rug" file="o4_rug_rug.obj"/>
    <mesh name="o4_rug_band" file="o4_rug_band.obj"/>
    <mesh name="o4_rug_band2" file="o4_rug_band2.obj"/>
    <mesh name="o4_rug_medallion" file="o4_rug_medallion.obj"/>
    <mesh name="o4_rug_medallion2" file="o4_rug_medallion2.obj"/>
    <mesh name="o4_rug_fringe" file="o4_rug_fringe.obj"/>
    <mesh name="o5_lamp_metal" file="o5_lamp_metal.obj"/>
    <mesh name="o5_lamp_shade" file="o5_lamp_shade.obj"/>
    <mesh name="o5_lamp_bulb" file="o5_lamp_bulb.obj"/>
    <mesh name="o6_picture_frame" file="o6_picture_frame.obj"/>
    <mesh name="o6_picture_canvas" file="o6_picture_canvas.obj"/>
    <mesh name="o6_picture_paint" file="o6_picture_paint.obj"/>
    <mesh name="o7_sofa_base" file="o7_sofa_base.obj"/>
    <mesh name="o7_sofa_feet" file="o7_sofa_feet.obj"/>
    <mesh name="o7_sofa_cushion" file="o7_sofa_cushion.obj"/>
    <mesh name="o7_sofa_pillow" file="o7_sofa_pillow.obj"/>
    <mesh name="o8_coffee_table_top" file="o8_coffee_table_top.obj"/>
    <mesh name="o9_rug_rug" file="o9_rug_rug.obj"/>
    <mesh name="o9_rug_band" file="o9_rug_band.obj"/>
    <mesh name="o9_rug_band2" file="o9_rug_band2.obj"/>
    <mesh name="o9_rug_medallion" file="o9_rug_medallion.obj"/>
    <mesh name="o9_rug_medallion2" file="o9_rug_medallion2.obj"/>
    <mesh name="o9_rug_fringe" file="o9_rug_fringe.obj"/>
    <mesh name="o10_picture_frame" file="o10_picture_frame.obj"/>
    <mesh name="o10_picture_canvas" file="o10_picture_canvas.obj"/>
    <mesh name="o10_picture_paint" file="o10_picture_paint.obj"/>
    <mesh name="o11_fridge_body" file="o11_fridge_body.obj"/>
    <mesh name="o11_fridge_kick" file="o11_fridge_kick.obj"/>
    <mesh name="o11_fridge_door" file="o11_fridge_door.obj"/>
    <mesh name="o11_fridge_handle" file="o11_fridge_handle.obj"/>
    <mesh name="o11_fridge_gap" file="o11_fridge_gap.obj"/>
    <mesh name="o11_fridge_note" file="o11_fridge_note.obj"/>
    <mesh name="o12_stove_body" file="o12_stove_body.obj"/>
    <mesh name="o12_stove_top" file="o12_stove_top.obj"/>
    <mesh name="o12_stove_knob" file="o12_stove_knob.obj"/>
    <mesh name="o12_stove_display" file="o12_stove_display.obj"/>
    <mesh name="o12_stove_burner" file="o12_stove_burner.obj"/>
    <mesh name="o12_stove_cap" file="o12_stove_cap.obj"/>
    <mesh name="o12_stove_grate" file="o12_stove_grate.obj"/>
    <mesh name="o12_stove_door" file="o12_stove_door.obj"/>
    <mesh name="o12_stove_window" file="o12_stove_window.obj"/>
    <mesh name="o12_stove_handle" file="o12_stove_handle.obj"/>
    <mesh name="o12_stove_trim" file="o12_stove_trim.obj"/>
    <mesh name="o13_sink_body" file="o13_sink_body.obj"/>
    <mesh name="o13_sink_top" file="o13_sink_top.obj"/>
    <mesh name="o13_sink_basin" file="o13_sink_basin.obj"/>
    <mesh name="o14_toilet_ceramic" file="o14_toilet_ceramic.obj"/>
    <mesh name="o14_toilet_seat" file="o14_toilet_seat.obj"/>
    <mesh name="o15_sink_body" file="o15_sink_body.obj"/>
    <mesh name="o15_sink_basin" file="o15_sink_basin.obj"/>
    <mesh name="o15_sink_mirror" file="o15_sink_mirror.obj"/>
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
    <geom name="o0_bed_frame" mesh="o0_bed_frame" material="mat_o0_bed_frame" group="2"/>
    <geom name="o0_bed_post" mesh="o0_bed_post" material="mat_o0_bed_post" group="2"/>
    <geom name="o0_bed_sheet" mesh="o0_bed_sheet" material="mat_o0_bed_sheet" group="2"/>
    <geom name="o0_bed_duvet" mesh="o0_bed_duvet" material="mat_o0_bed_duvet" group="2"/>
    <geom name="o0_bed_fold" mesh="o0_bed_fold" material="mat_o0_bed_fold" group="2"/>
    <geom name="o0_bed_pillow" mesh="o0_bed_pillow" material="mat_o0_bed_pillow" group="2"/>
    <geom name="o1_wardrobe_body" mesh="o1_wardrobe_body" material="mat_o1_wardrobe_body" group="2"/>
    <geom name="o1_wardrobe_trim" mesh="o1_wardrobe_trim" material="mat_o1_wardrobe_trim" group="2"/>
    <geom name="o1_wardrobe_door" mesh="o1_wardrobe_door" material="mat_o1_wardrobe_door" group="2"/>
    <geom name="o1_wardrobe_panel" mesh="o1_wardrobe_panel" material="mat_o1_wardrobe_panel" group="2"/>
    <geom name="o1_wardrobe_metal" mesh="o1_wardrobe_metal" material="mat_o1_wardrobe_metal" group="2"/>
    <geom name="o2_bed_frame" mesh="o2_bed_frame" material="mat_o2_bed_frame" group="2"/>
    <geom name="o2_bed_sheet" mesh="o2_bed_sheet" material="mat_o2_bed_sheet" group="2"/>
    <geom name="o2_bed_duvet" mesh="o2_bed_duvet" material="mat_o2_bed_duvet" group="2"/>
    <geom name="o2_bed_fold" mesh="o2_bed_fold" material="mat_o2_bed_fold" group="2"/>
    <geom name="o2_bed_patch3" mesh="o2_bed_patch3" material="mat_o2_bed_patch3" group="2"/>
    <geom name="o2_bed_patch0" mesh="o2_bed_patch0" material="mat_o2_bed_patch0" group="2"/>
    <geom name="o2_bed_patch1" mesh="o2_bed_patch1" material="mat_o2_bed_patch1" group="2"/>
    <geom name="o2_bed_patch2" mesh="o2_bed_patch2" material="mat_o2_bed_patch2" group="2"/>
    <geom name="o2_bed_pillow" mesh="o2_bed_pillow" material="mat_o2_bed_pillow" group="2"/>
    <geom name="o3_wardrobe_body" mesh="o3_wardrobe_body" material="mat_o3_wardrobe_body" group="2"/>
    <geom name="o3_wardrobe_trim" mesh="o3_wardrobe_trim" material="mat_o3_wardrobe_trim" group="2"/>
    <geom name="o3_wardrobe_door" mesh="o3_wardrobe_door" material="mat_o3_wardrobe_door" group="2"/>
    <geom name="o3_wardrobe_panel" mesh="o3_wardrobe_panel" material="mat_o3_wardrobe_panel" group="2"/>
    <geom name="o3_wardrobe_metal" mesh="o3_wardrobe_metal" material="mat_o3_wardrobe_metal" group="2"/>
    <geom name="o4_rug_rug" mesh="o4_rug_rug" material="mat_o4_rug_rug" group="3"/>
    <geom name="o4_rug_band" mesh="o4_rug_band" material="mat_o4_rug_band" group="3"/>
    <geom name="o4_rug_band2" mesh="o4_rug_band2" material="mat_o4_rug_band2" group="3"/>
    <geom name="o4_rug_medallion" mesh="o4_rug_medallion" material="mat_o4_rug_medallion" group="3"/>
    <geom name="o4_rug_medallion2" mesh="o4_rug_medallion2" material="mat_o4_rug_medallion2" group="3"/>
    <geom name="o4_rug_fringe" mesh="o4_rug_fringe" material="mat_o4_rug_fringe" group="3"/>
    <geom name="o5_lamp_metal" mesh="o5_lamp_metal" material="mat_o5_lamp_metal" group="2"/>
    <geom name="o5_lamp_shade" mesh="o5_lamp_shade" material="mat_o5_lamp_shade" group="2"/>
    <geom name="o5_lamp_bulb" mesh="o5_lamp_bulb" material="mat_o5_lamp_bulb" group="2"/>
    <geom name="o6_picture_frame" mesh="o6_picture_frame" material="mat_o6_picture_frame" group="2"/>
    <geom name="o6_picture_canvas" mesh="o6_picture_canvas" material="mat_o6_picture_canvas" group="2"/>
    <geom name="o6_picture_paint" mesh="o6_picture_paint" material="mat_o6_picture_paint" group="2"/>
    <geom name="o7_sofa_base" mesh="o7_sofa_base" material="mat_o7_sofa_base" group="2"/>
    <geom name="o7_sofa_feet" mesh="o7_sofa_feet" material="mat_o7_sofa_feet" group="2"/>
    <geom name="o7_sofa_cushion" mesh="o7_sofa_cushion" material="mat_o7_sofa_cushion" group="2"/>
    <geom name="o7_sofa_pillow" mesh="o7_sofa_pillow" material="mat_o7_sofa_pillow" group="2"/>
    <geom name="o8_coffee_table_top" mesh="o8_coffee_table_top" material="mat_o8_coffee_table_top" group="2"/>
    <geom name="o9_rug_rug" mesh="o9_rug_rug" material="mat_o9_rug_rug" group="3"/>
    <geom name="o9_rug_band" mesh="o9_rug_band" material="mat_o9_rug_band" group="3"/>
    <geom name="o9_rug_band2" mesh="o9_rug_band2" material="mat_o9_rug_band2" group="3"/>
    <geom name="o9_rug_medallion" mesh="o9_rug_medallion" material="mat_o9_rug_medallion" group="3"/>
    <geom name="o9_rug_medallion2" mesh="o9_rug_medallion2" material="mat_o9_rug_medallion2" group="3"/>
    <geom name="o9_rug_fringe" mesh="o9_rug_fringe" material="mat_o9_rug_fringe" group="3"/>
    <geom name="o10_picture_frame" mesh="o10_picture_frame" material="mat_o10_picture_frame" group="2"/>
    <geom name="o10_picture_canvas" mesh="o10_picture_canvas" material="mat_o10_picture_canvas" group="2"/>
    <geom name="o10_picture_paint" mesh="o10_picture_paint" material="mat_o10_picture_paint" group="2"/>
    <geom name="o11_fridge_body" mesh="o11_fridge_body" material="mat_o11_fridge_body" group="2"/>
    <geom name="o11_fridge_kick" mesh="o11_fridge_kick" material="mat_o11_fridge_kick" group="2"/>
    <geom name="o11_fridge_door" mesh="o11_fridge_door" material="mat_o11_fridge_door" group="2"/>
    <geom name="o11_fridge_handle" mesh="o11_fridge_handle" material="mat_o11_fridge_handle" group="2"/>
    <geom name="o11_fridge_gap" mesh="o11_fridge_gap" material="mat_o11_fridge_gap" group="2"/>
    <geom name="o11_fridge_note" mesh="o11_fridge_note" material="mat_o11_fridge_note" group="2"/>
    <geom name="o12_stove_body" mesh="o12_stove_body" material="mat_o12_stove_body" group="2"/>
    <geom name="o12_stove_top" mesh="o12_stove_top" material="mat_o12_stove_top" group="2"/>
    <geom name="o12_stove_knob" mesh="o12_stove_knob" material="mat_o12_stove_knob" group="2"/>
    <geom name="o12_stove_display" mesh="o12_stove_display" material="mat_o12_stove_display" group="2"/>
    <geom name="o12_stove_burner" mesh="o12_stove_burner" material="mat_o12_stove_burner" group="2"/>
    <geom name="o12_stove_cap" mesh="o12_stove_cap" material="mat_o12_stove_cap" group="2"/>
    <geom name="o12_stove_grate" mesh="o12_stove_grate" material="mat_o12_stove_grate" group="2"/>
    <geom name="o12_stove_door" mesh="o12_stove_door" material="mat_o12_stove_door" group="2"/>
    <geom name="o12_stove_window" mesh="o12_stove_window" material="mat_o12_stove_window" group="2"/>
    <geom name="o12_stove_handle" mesh="o12_stove_handle" material="mat_o12_stove_handle" group="2"/>
    <geom name="o12_stove_trim" mesh="o12_stove_trim" material="mat_o12_stove_trim" group="2"/>
    <geom name="o13_sink_body" mesh="o13_sink_body" material="mat_o13_sink_body" group="2"/>
    <geom name="o13_sink_top" mesh="o13_sink_top" material="mat_o13_sink_top" group="2"/>
    <geom name="o13_sink_basin" mesh="o13_sink_basin" material="mat_o13_sink_basin" group="2"/>
    <geom name="o14_toilet_ceramic" mesh="o14_toilet_ceramic" material="mat_o14_toilet_ceramic" group="2"/>
    <geom name="o14_toilet_seat" mesh="o14_toilet_seat" material="mat_o14_toilet_seat" group="2"/>
    <geom name="o15_sink_body" mesh="o15_sink_body" material="mat_o15_sink_body" group="2"/>
    <geom name="o15_sink_basin" mesh="o15_sink_basin" material="mat_o15_sink_basin" group="2"/>
    <geom name="o15_sink_mirror" mesh="o15_sink_mirror" material="mat_o15_sink_mirror" group="2"/>
  </worldbody>
</mujoco>
