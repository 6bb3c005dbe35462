<?xml version="1.0" encoding="utf-8"?>
<!-- A scene where Whitted ray tracing is exact, for its reference test against Mitsuba's `path`.
     Why the two transports agree: the only lit diffuse surface is the floor, made of coplanar
     pieces (a plane cannot see itself); it is lit only by delta lights (point, spot), which no
     path can reach by BSDF sampling; and every specular surface the floor can see is vertical
     (a mirror wall, a tall glass slab), so light leaving the floor upwards stays upwards and
     escapes (there is no environment). The curved glass and gold spheres and the glass cube hang
     below the floor's plane, where the floor cannot see them, and see only the floor's black
     underside, each other and emissive strips below. So every path is E S* D L (delta light) or
     E S* L, both of which Whitted traces exactly; the occluder above the floor is black. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="8"/>
    <default name="hide_emitters" value="true"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
        <boolean name="hide_emitters" value="$hide_emitters"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world"><lookat origin="0, 2.2, 6" target="0, -0.4, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="floor">
        <texture type="bitmap" name="reflectance">
            <string name="filename" value="../textures/checker.png"/>
            <string name="filter_type" value="nearest"/>
        </texture>
    </bsdf>
    <!-- The floor: x in [-3, 3], z in [-3, 1.5] at y = 0, less the slab's footprint. -->
    <shape type="rectangle">
        <transform name="to_world"><scale x="1.5" y="2.25"/><rotate x="1" angle="-90"/><translate x="-1.5" z="-0.75"/></transform>
        <ref id="floor"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="1.5" y="1.275"/><rotate x="1" angle="-90"/><translate x="1.5" z="0.225"/></transform>
        <ref id="floor"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="1.5" y="0.85"/><rotate x="1" angle="-90"/><translate x="1.5" z="-2.15"/></transform>
        <ref id="floor"/>
    </shape>

    <!-- Vertical specular surfaces the floor sees. -->
    <shape type="rectangle">
        <transform name="to_world"><scale x="1.5" y="2.25"/><translate x="-1.5" y="0.75" z="-3"/></transform>
        <bsdf type="conductor"/>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale x="1.5" y="3.75" z="0.125"/><translate x="1.5" y="2.25" z="-1.175"/></transform>
        <bsdf type="dielectric"/>
    </shape>

    <!-- A black occluder: it casts shadows and reflects nothing. -->
    <shape type="sphere">
        <point name="center" value="-1.2, 0.45, -0.2"/><float name="radius" value="0.45"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>
    </shape>

    <!-- Below the floor's plane: curved specular objects and what they see. -->
    <shape type="sphere">
        <point name="center" value="-0.8, -0.75, 2.4"/><float name="radius" value="0.55"/>
        <bsdf type="dielectric"/>
    </shape>
    <shape type="sphere">
        <point name="center" value="0.7, -0.75, 2.4"/><float name="radius" value="0.55"/>
        <bsdf type="conductor"><string name="material" value="Au"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.3"/><rotate x="0.70710678" y="0.70710678" angle="40"/><translate x="2.1" y="-0.7" z="2.6"/></transform>
        <bsdf type="dielectric"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="3" y="0.5"/><rotate x="1" angle="-90"/><translate y="-2.2" z="2"/></transform>
        <emitter type="area"><rgb name="radiance" value="0.9, 0.5, 0.3"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="3" y="0.5"/><rotate x="1" angle="-90"/><translate y="-2.2" z="3.4"/></transform>
        <emitter type="area"><rgb name="radiance" value="0.3, 0.6, 1.0"/></emitter>
    </shape>

    <emitter type="point">
        <point name="position" value="1.5, 3, 0.5"/>
        <rgb name="intensity" value="6"/>
    </emitter>
    <emitter type="spot">
        <transform name="to_world"><lookat origin="-2, 3.5, 1.5" target="-1, 0, -1" up="0, 1, 0"/></transform>
        <rgb name="intensity" value="30, 26, 20"/>
        <float name="cutoff_angle" value="25"/>
        <float name="beam_width" value="18"/>
    </emitter>
</scene>
