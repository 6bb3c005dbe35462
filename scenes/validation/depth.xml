<?xml version="1.0" encoding="utf-8"?>
<!-- Mitsuba's `depth` integrator: distances from the near clipping plane (`near`, 0.5 here so
     that a depth measured from the camera's origin is far off) to a floor, a sphere and a
     cube; rays above the horizon escape (depth 0). -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="near" value="0.5"/>

    <integrator type="depth"/>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <float name="near_clip" value="$near"/>
        <transform name="to_world"><lookat origin="0, 1.5, 5" target="0, 0.8, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
    </shape>
    <shape type="sphere">
        <point name="center" value="-0.8, 0.8, 0"/><float name="radius" value="0.8"/>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.5"/><rotate y="1" angle="30"/><translate x="1" y="0.5" z="0.8"/></transform>
    </shape>
</scene>
