<?xml version="1.0" encoding="utf-8"?>
<!-- A second scene where Whitted ray tracing is exact, with soft shadows: an area light and a
     uniform environment over a single diffuse floor with black occluders. Why the two
     transports agree: the floor is a plane (it cannot see itself) and sees only the lights,
     the environment and black surfaces, so its radiance is direct light alone, which Whitted
     estimates with shadow rays; the glass and gold spheres and the glass cube hang below the
     floor's plane, where the floor cannot see them, and are seen through specular paths
     E S* L that Whitted traces exactly. -->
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

    <shape type="rectangle">
        <transform name="to_world"><scale x="3" y="2.25"/><rotate x="1" angle="-90"/><translate z="-0.75"/></transform>
        <bsdf type="diffuse">
            <texture type="bitmap" name="reflectance">
                <string name="filename" value="../textures/checker.png"/>
                <string name="filter_type" value="nearest"/>
            </texture>
        </bsdf>
    </shape>

    <!-- Black occluders: they cast soft shadows and reflect nothing. -->
    <shape type="sphere">
        <point name="center" value="-1.2, 0.5, -0.6"/><float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale x="0.4" y="0.6" z="0.4"/><rotate y="1" angle="30"/><translate x="1.2" y="0.62" z="-1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>
    </shape>

    <!-- Below the floor's plane: curved specular objects. -->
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
        <transform name="to_world"><scale x="1" y="0.6"/><rotate x="1" angle="110"/><translate x="0.5" y="3" z="0.8"/></transform>
        <emitter type="area"><rgb name="radiance" value="6, 5.5, 4.5"/></emitter>
    </shape>
    <emitter type="envmap">
        <string name="filename" value="../textures/sky.exr"/>
        <float name="scale" value="0.5"/>
        <transform name="to_world"><rotate y="1" angle="200"/></transform>
    </emitter>
</scene>
