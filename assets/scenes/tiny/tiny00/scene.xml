<mujoco model="tiny00">
  <compiler meshdir="meshes" texturedir="textures" angle="degree"/>
  <visual>
    <global offwidth="1024" offheight="1024" fovy="60"/>
    <quality offsamples="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.38 0.38 0.38" specular="0.05 0.05 0.05"/>
    <map znear="0.002" zfar="10"/>
  </visual>
  <statistic center="4.025 3.15 1.3" extent="5.111"/>
  <default>
    <geom type="mesh" contype="0" conaffinity="0"/>
    <mesh inertia="shell"/>
  </default>
  <asset>
    <texture name="tex_floor_r0" type="2d" file="floor_r0.png"/>
    <texture name="tex_floor_r1" type="2d" file="floor_r1.png"/>
    <texture name="tex_floor_r2" type="2d" file="floor_r2.png"/>
    <texture name="tex_floor_r3" type="2d" file="floor_r3.png"/>
    <texture name="tex_wall_r1" type="2d" file="wall_r1.png"/>
    <material name="mat_floor_r0" texture="tex_floor_r0" rgba="1 1 1 1" specular="0" shininess="0"/>
    <material name="mat_wall_r0" rgba="0.6626 0.6379 0.8255 1" specular="0.1" shininess="0.2"/>
    <material name="mat_floor_r1" texture="tex_floor_r1" rgba="1 1 1 1" specular="0.4" shininess="0.6"/>
    <material name="mat_wall_r1" texture="tex_wall_r1" rgba="1 1 1 1" specular="0.4" shininess="0.6"/>
    <material name="mat_floor_r2" texture="tex_floor_r2" rgba="1 1 1 1" specular="0.3" shininess="0.5"/>
    <material name="mat_wall_r2" rgba="0.8495 0.8202 0.757 1" specular="0.1" shininess="0.2"/>
    <material name="mat_floor_r3" texture="tex_floor_r3" rgba="1 1 1 1" specular="0.2" shininess="0.3"/>
    <material name="mat_wall_r3" rgba="0.8372 0.805 0.7117 1" specular="0.1" shininess="0.2"/>
    <material name="mat_ceiling" rgba="0.95 0.95 0.94 1" specular="0.1" shininess="0.2"/>
    <material name="mat_exterior" rgba="0.85 0.84 0.8 1" specular="0.1" shininess="0.2"/>
    <material name="mat_thresholds" rgba="0.55 0.42 0.3 1" specular="0.1" shininess="0.2"/>
    <material name="mat_door_frames" rgba="0.96 0.95 0.92 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_bed_frame" rgba="0.55 0.38 0.24 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_bed_post" rgba="0.36 0.24 0.16 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_bed_sheet" rgba="0.93 0.93 0.91 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_bed_duvet" rgba="0.28 0.3 0.36 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_bed_fold" rgba="0.378 0.405 0.486 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_bed_patch1" rgba="0.45 0.5 0.58 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_bed_patch0" rgba="0.364 0.39 0.468 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_bed_patch2" rgba="0.93 0.93 0.91 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_bed_patch3" rgba="0.35 0.45 0.35 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o0_bed_pillow" rgba="0.93 0.93 0.91 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_rug_rug" rgba="0.6 0.45 0.25 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_rug_band" rgba="0.9 0.85 0.7 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_rug_band2" rgba="0.62 0.3 0.28 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_rug_medallion" rgba="0.9 0.85 0.7 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_rug_medallion2" rgba="0.6 0.45 0.25 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o1_rug_fringe" rgba="0.9 0.85 0.7 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_toilet_ceramic" rgba="0.96 0.96 0.96 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o2_toilet_seat" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o3_sink_body" rgba="0.82 0.72 0.58 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o3_sink_basin" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o3_sink_mirror" rgba="0.75 0.82 0.85 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o4_fridge_body" rgba="0.8184 0.8184 0.8008 1" specular="0.6" shininess="0.6"/>
    <material name="mat_o4_fridge_kick" rgba="0.05 0.05 0.05 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o4_fridge_door" rgba="0.93 0.93 0.91 1" specular="0.6" shininess="0.6"/>
    <material name="mat_o4_fridge_handle" rgba="0.85 0.85 0.87 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o4_fridge_gap" rgba="0.04 0.04 0.04 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o4_fridge_note" rgba="0.9 0.45 0.4 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o5_stove_body" rgba="0.93 0.93 0.91 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o5_stove_top" rgba="0.06 0.06 0.07 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o5_stove_knob" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o5_stove_display" rgba="0.1 0.25 0.3 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o5_stove_burner" rgba="0.3 0.3 0.32 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o5_stove_cap" rgba="0.5 0.5 0.52 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o5_stove_grate" rgba="0.12 0.12 0.13 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o5_stove_door" rgba="0.8835 0.8835 0.8645 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o5_stove_window" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o5_stove_handle" rgba="0.74 0.75 0.77 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o5_stove_trim" rgba="0.744 0.744 0.728 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o6_sink_body" rgba="0.93 0.93 0.91 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o6_sink_top" rgba="0.85 0.82 0.78 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o6_sink_basin" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o7_sofa_base" rgba="0.28 0.3 0.36 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o7_sofa_feet" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o7_sofa_cushion" rgba="0.3304 0.354 0.4248 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o7_sofa_pillow" rgba="0.62 0.3 0.28 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o8_tv_stand_body" rgba="0.15 0.108 0.084 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o8_tv_stand_door" rgba="0.275 0.198 0.154 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o8_tv_stand_metal" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o8_tv_stand_trim" rgba="0.15 0.15 0.17 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o8_tv_stand_tv" rgba="0.08 0.08 0.09 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o8_tv_stand_screen" rgba="0.9 0.55 0.3 1" specular="0.1" shininess="0.2" emission="0.6"/>
    <material name="mat_o8_tv_stand_screen_lo" rgba="0.25 0.55 0.25 1" specular="0.1" shininess="0.2" emission="0.6"/>
    <material name="mat_o8_tv_stand_screen_fg" rgba="0.7 0.65 0.55 1" specular="0.1" shininess="0.2" emission="0.6"/>
    <material name="mat_o9_armchair_base" rgba="0.45 0.5 0.58 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o9_armchair_feet" rgba="0.55 0.38 0.24 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o9_armchair_cushion" rgba="0.531 0.59 0.6844 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o9_armchair_pillow" rgba="0.62 0.3 0.28 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o10_rug_rug" rgba="0.55 0.12 0.12 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o10_rug_band" rgba="0.85 0.8 0.72 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o10_rug_band2" rgba="0.7 0.65 0.55 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o10_rug_medallion" rgba="0.85 0.8 0.72 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o10_rug_medallion2" rgba="0.55 0.12 0.12 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o10_rug_fringe" rgba="0.85 0.8 0.72 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o11_bookshelf_frame" rgba="0.55 0.38 0.24 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o11_bookshelf_book3" rgba="0.2 0.45 0.3 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o11_bookshelf_book2" rgba="0.85 0.7 0.25 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o11_bookshelf_book0" rgba="0.62 0.15 0.12 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o11_bookshelf_book1" rgba="0.15 0.3 0.55 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o11_bookshelf_trim" rgba="0.495 0.342 0.216 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o12_lamp_metal" rgba="0.62 0.63 0.65 1" specular="0.1" shininess="0.2"/>
    <material name="mat_o12_lamp_shade" rgba="0.97 0.92 0.78 1" specular="0.1" shininess="0.2" emission="0.5"/>
    <material name="mat_o12_lamp_bulb" rgba="1 0.95 0.8 1" specular="0.1" shininess="0.2" emission="0.8"/>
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
    <mesh name="o0_bed_frame" file="o0_bed_frame.obj"/>
    <mesh name="o0_bed_post" file="o0_bed_post.obj"/>
    <mesh name="o0_bed_sheet" file="o0_bed_sheet.obj"/>
    <mesh name="o0_bed_duvet" file="o0_bed_duvet.obj"/>
    <mesh name="o0_bed_fold" file="o0_bed_fold.obj"/>
    <mesh name="o0_bed_patch1" file="o0_bed_patch1.obj"/>
    <mesh name="o0_bed_patch0" file="o0_bed_patch0.obj"/>
    <mesh name="o0_bed_patch2" file="o0_bed_patch2.obj"/>
    <mesh name="o0_bed_patch3" file="o0_bed_patch3.obj"/>
    <mesh name="o0_bed_pillow" file="o0_bed_pillow.obj"/>
    <mesh name="o1_rug_rug" file="o1_rug_rug.obj"/>
    <mesh name="o1_rug_band" file="o1_rug_band.obj"/>
    <mesh name="o1_rug_band2" file="o1_rug_band2.obj"/>
    <mesh name="o1_rug_medallion" file="o1_rug_medallion.obj"/>
    <mesh name="o1_rug_medallion2" file="o1_rug_medallion2.obj"/>
    <mesh name="o1_rug_fringe" file="o1_rug_fringe.obj"/>
    <mesh name="o2_toilet_ceramic" file="o2_toilet_ceramic.obj"/>
    <mesh name="o2_toilet_seat" file="o2_toilet_seat.obj"/>
    <mesh name="o3_sink_body" file="o3_sink_body.obj"/>
    <mesh name="o3_sink_basin" file="o3_sink_basin.obj"/>
    <mesh name="o3_sink_mirror" file="o3_sink_mirror.obj"/>
    <mesh name="o4_fridge_body" file="o4_fridge_body.obj"/>
    <mesh name="o4_fridge_kick" file="o4_fridge_kick.obj"/>
    <mesh name="o4_fridge_door" file="o4_fridge_door.obj"/>
    <mesh name="o4_fridge_handle" file="o4_fridge_handle.obj"/>
    <mesh name="o4_fridge_gap" file="o4_fridge_gap.obj"/>
    <mesh name="o4_fridge_note" file="o4_fridge_note.obj"/>
    <mesh name="o5_stove_body" file="o5_stove_body.obj"/>
    <mesh name="o5_stove_top" file="o5_stove_top.obj"/>
    <mesh name="o5_stove_knob" file="o5_stove_knob.obj"/>
    <mesh name="o5_stove_display" file="o5_stove_display.obj"/>
    <mesh name="o5_stove_burner" file="o5_stove_burner.obj"/>
    <mesh name="o5_stove_cap" file="o5_stove_cap.obj"/>
    <mesh name="o5_stove_grate" file="o5_stove_grate.obj"/>
    <mesh name="o5_stove_door" file="o5_stove_door.obj"/>
    <mesh name="o5_stove_window" file="o5_stove_window.obj"/>
    <mesh name="o5_stove_handle" file="o5_stove_handle.obj"/>
    <mesh name="o5_stove_trim" file="o5_stove_trim.obj"/>
    <mesh name="o6_sink_body" file="o6_sink_body.obj"/>
    <mesh name="o6_sink_top" file="o6_sink_top.obj"/>
    <mesh name="o6_sink_basin" file="o6_sink_basin.obj"/>
    <mesh name="o7_sofa_base" file="o7_sofa_base.obj"/>
    <mesh name="o7_sofa_feet" file="o7_sofa_feet.obj"/>
    <mesh name="o7_sofa_cushion" file="o7_sofa_cushion.obj"/>
    <mesh name="o7_sofa_pillow" file="o7_sofa_pillow.obj"/>
    <mesh name="o8_tv_stand_body" file="o8_tv_stand_body.obj"/>
    <mesh name="o8_tv_stand_door" file="o8_tv_stand_door.obj"/>
    <mesh name="o8_tv_stand_metal" file="o8_tv_stand_metal.obj"/>
    <mesh name="o8_tv_stand_trim" file="o8_tv_stand_trim.obj"/>
    <mesh name="o8_tv_stand_tv" file="o8_tv_stand_tv.obj"/>
    <mesh name="o8_tv_stand_screen" file="o8_tv_stand_screen.obj"/>
    <mesh name="o8_tv_stand_screen_lo" file="o8_tv_stand_screen_lo.obj"/>
    <mesh name="o8_tv_stand_screen_fg" file="o8_tv_stand_screen_fg.obj"/>
    <mesh name="o9_armchair_base" file="o9_armchair_base.obj"/>
    <mesh name="o9_armchair_feet" file="o9_armchair_feet.obj"/>
    <mesh name="o9_armchair_cushion" file="o9_armchair_cushion.obj"/>
    <mesh name="o9_armchair_pillow" file="o9_armchair_pillow.obj"/>
    <mesh name="o10_rug_rug" file="o10_rug_rug.obj"/>
    <mesh name="o10_rug_band" file="o10_rug_band.obj"/>
    <mesh name="o10_rug_band2" file="o10_rug_band2.obj"/>
    <mesh name="o10_rug_medallion" file="o10_rug_medallion.obj"/>
    <mesh name="o10_rug_medallion2" file="o10_rug_medallion2.obj"/>
    <mesh name="o10_rug_fringe" file="o10_rug_fringe.obj"/>
    <mesh name="o11_bookshelf_frame" file="o11_bookshelf_frame.obj"/>
    <mesh name="o11_bookshelf_book3" file="o11_bookshelf_book3.obj"/>
    <mesh name="o11_bookshelf_book2" file="o11_bookshelf_book2.obj"/>
    <mesh name="o11_bookshelf_book0" file="o11_bookshelf_book0.obj"/>
    <mesh name="o11_bookshelf_book1" file="o11_bookshelf_book1.obj"/>
    <mesh name="o11_bookshelf_trim" file="o11_bookshelf_trim.obj"/>
    <mesh name="o12_lamp_metal" file="o12_lamp_metal.obj"/>
    <mesh name="o12_lamp_shade" file="o12_lamp_shade.obj"/>
    <mesh name="o12_lamp_bulb" file="o12_lamp_bulb.obj"/>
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
    <geom name="o0_bed_frame" mesh="o0_bed_frame" material="mat_o0_bed_frame" group="2"/>
    <geom name="o0_bed_post" mesh="o0_bed_post" material="mat_o0_bed_post" group="2"/>
    <geom name="o0_bed_sheet" mesh="o0_bed_sheet" material="mat_o0_bed_sheet" group="2"/>
    <geom name="o0_bed_duvet" mesh="o0_bed_duvet" material="mat_o0_bed_duvet" group="2"/>
    <geom name="o0_bed_fold" mesh="o0_bed_fold" material="mat_o0_bed_fold" group="2"/>
    <geom name="o0_bed_patch1" mesh="o0_bed_patch1" material="mat_o0_bed_patch1" group="2"/>
    <geom name="o0_bed_patch0" mesh="o0_bed_patch0" material="mat_o0_bed_patch0" group="2"/>
    <geom name="o0_bed_patch2" mesh="o0_bed_patch2" material="mat_o0_bed_patch2" group="2"/>
    <geom name="o0_bed_patch3" mesh="o0_bed_patch3" material="mat_o0_bed_patch3" group="2"/>
    <geom name="o0_bed_pillow" mesh="o0_bed_pillow" material="mat_o0_bed_pillow" group="2"/>
    <geom name="o1_rug_rug" mesh="o1_rug_rug" material="mat_o1_rug_rug" group="3"/>
    <geom name="o1_rug_band" mesh="o1_rug_band" material="mat_o1_rug_band" group="3"/>
    <geom name="o1_rug_band2" mesh="o1_rug_band2" material="mat_o1_rug_band2" group="3"/>
    <geom name="o1_rug_medallion" mesh="o1_rug_medallion" material="mat_o1_rug_medallion" group="3"/>
    <geom name="o1_rug_medallion2" mesh="o1_rug_medallion2" material="mat_o1_rug_medallion2" group="3"/>
    <geom name="o1_rug_fringe" mesh="o1_rug_fringe" material="mat_o1_rug_fringe" group="3"/>
    <geom name="o2_toilet_ceramic" mesh="o2_toilet_ceramic" material="mat_o2_toilet_ceramic" group="2"/>
    <geom name="o2_toilet_seat" mesh="o2_toilet_seat" material="mat_o2_toilet_seat" group="2"/>
    <geom name="o3_sink_body" mesh="o3_sink_body" material="mat_o3_sink_body" group="2"/>
    <geom name="o3_sink_basin" mesh="o3_sink_basin" material="mat_o3_sink_basin" group="2"/>
    <geom name="o3_sink_mirror" mesh="o3_sink_mirror" material="mat_o3_sink_mirror" group="2"/>
    <geom name="o4_fridge_body" mesh="o4_fridge_body" material="mat_o4_fridge_body" group="2"/>
    <geom name="o4_fridge_kick" mesh="o4_fridge_kick" material="mat_o4_fridge_kick" group="2"/>
    <geom name="o4_fridge_door" mesh="o4_fridge_door" material="mat_o4_fridge_door" group="2"/>
    <geom name="o4_fridge_handle" mesh="o4_fridge_handle" material="mat_o4_fridge_handle" group="2"/>
    <geom name="o4_fridge_gap" mesh="o4_fridge_gap" material="mat_o4_fridge_gap" group="2"/>
    <geom name="o4_fridge_note" mesh="o4_fridge_note" material="mat_o4_fridge_note" group="2"/>
    <geom name="o5_stove_body" mesh="o5_stove_body" material="mat_o5_stove_body" group="2"/>
    <geom name="o5_stove_top" mesh="o5_stove_top" material="mat_o5_stove_top" group="2"/>
    <geom name="o5_stove_knob" mesh="o5_stove_knob" material="mat_o5_stove_knob" group="2"/>
    <geom name="o5_stove_display" mesh="o5_stove_display" material="mat_o5_stove_display" group="2"/>
    <geom name="o5_stove_burner" mesh="o5_stove_burner" material="mat_o5_stove_burner" group="2"/>
    <geom name="o5_stove_cap" mesh="o5_stove_cap" material="mat_o5_stove_cap" group="2"/>
    <geom name="o5_stove_grate" mesh="o5_stove_grate" material="mat_o5_stove_grate" group="2"/>
    <geom name="o5_stove_door" mesh="o5_stove_door" material="mat_o5_stove_door" group="2"/>
    <geom name="o5_stove_window" mesh="o5_stove_window" material="mat_o5_stove_window" group="2"/>
    <geom name="o5_stove_handle" mesh="o5_stove_handle" material="mat_o5_stove_handle" group="2"/>
    <geom name="o5_stove_trim" mesh="o5_stove_trim" material="mat_o5_stove_trim" group="2"/>
    <geom name="o6_sink_body" mesh="o6_sink_body" material="mat_o6_sink_body" group="2"/>
    <geom name="o6_sink_top" mesh="o6_sink_top" material="mat_o6_sink_top" group="2"/>
    <geom name="o6_sink_basin" mesh="o6_sink_basin" material="mat_o6_sink_basin" group="2"/>
    <geom name="o7_sofa_base" mesh="o7_sofa_base" material="mat_o7_sofa_base" group="2"/>
    <geom name="o7_sofa_feet" mesh="o7_sofa_feet" material="mat_o7_sofa_feet" group="2"/>
    <geom name="o7_sofa_cushion" mesh="o7_sofa_cushion" material="mat_o7_sofa_cushion" group="2"/>
    <geom name="o7_sofa_pillow" mesh="o7_sofa_pillow" material="mat_o7_sofa_pillow" group="2"/>
    <geom name="o8_tv_stand_body" mesh="o8_tv_stand_body" material="mat_o8_tv_stand_body" group="2"/>
    <geom name="o8_tv_stand_door" mesh="o8_tv_stand_door" material="mat_o8_tv_stand_door" group="2"/>
    <geom name="o8_tv_stand_metal" mesh="o8_tv_stand_metal" material="mat_o8_tv_stand_metal" group="2"/>
    <geom name="o8_tv_stand_trim" mesh="o8_tv_stand_trim" material="mat_o8_tv_stand_trim" group="2"/>
    <geom name="o8_tv_stand_tv" mesh="o8_tv_stand_tv" material="mat_o8_tv_stand_tv" group="2"/>
    <geom name="o8_tv_stand_screen" mesh="o8_tv_stand_screen" material="mat_o8_tv_stand_screen" group="2"/>
    <geom name="o8_tv_stand_screen_lo" mesh="o8_tv_stand_screen_lo" material="mat_o8_tv_stand_screen_lo" group="2"/>
    <geom name="o8_tv_stand_screen_fg" mesh="o8_tv_stand_screen_fg" material="mat_o8_tv_stand_screen_fg" group="2"/>
    <geom name="o9_armchair_base" mesh="o9_armchair_base" material="mat_o9_armchair_base" group="2"/>
    <geom name="o9_armchair_feet" mesh="o9_armchair_feet" material="mat_o9_armchair_feet" group="2"/>
    <geom name="o9_armchair_cushion" mesh="o9_armchair_cushion" material="mat_o9_armchair_cushion" group="2"/>
    <geom name="o9_armchair_pillow" mesh="o9_armchair_pillow" material="mat_o9_armchair_pillow" group="2"/>
    <geom name="o10_rug_rug" mesh="o10_rug_rug" material="mat_o10_rug_rug" group="3"/>
    <geom name="o10_rug_band" mesh="o10_rug_band" material="mat_o10_rug_band" group="3"/>
    <geom name="o10_rug_band2" mesh="o10_rug_band2" material="mat_o10_rug_band2" group="3"/>
    <geom name="o10_rug_medallion" mesh="o10_rug_medallion" material="mat_o10_rug_medallion" group="3"/>
    <geom name="o10_rug_medallion2" mesh="o10_rug_medallion2" material="mat_o10_rug_medallion2" group="3"/>
    <geom name="o10_rug_fringe" mesh="o10_rug_fringe" material="mat_o10_rug_fringe" group="3"/>
    <geom name="o11_bookshelf_frame" mesh="o11_bookshelf_frame" material="mat_o11_bookshelf_frame" group="2"/>
    <geom name="o11_bookshelf_book3" mesh="o11_bookshelf_book3" material="mat_o11_bookshelf_book3" group="2"/>
    <geom name="o11_bookshelf_book2" mesh="o11_bookshelf_book2" material="mat_o11_bookshelf_book2" group="2"/>
    <geom name="o11_bookshelf_book0" mesh="o11_bookshelf_book0" material="mat_o11_bookshelf_book0" group="2"/>
    <geom name="o11_bookshelf_book1" mesh="o11_bookshelf_book1" material="mat_o11_bookshelf_book1" group="2"/>
    <geom name="o11_bookshelf_trim" mesh="o11_bookshelf_trim" material="mat_o11_bookshelf_trim" group="2"/>
    <geom name="o12_lamp_metal" mesh="o12_lamp_metal" material="mat_o12_lamp_metal" group="2"/>
    <geom name="o12_lamp_shade" mesh="o12_lamp_shade" material="mat_o12_lamp_shade" group="2"/>
    <geom name="o12_lamp_bulb" mesh="o12_lamp_bulb" material="mat_o12_lamp_bulb" group="2"/>
  </worldbody>
</mujoco>
