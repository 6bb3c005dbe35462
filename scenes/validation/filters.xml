<?xml version="1.0" encoding="utf-8"?>
<!-- The reconstruction filters (`filter`: mitchell, catmullrom, lanczos) on sharp edges: a
     fine checkerboard floor, a sphere's silhouette and a bright light seen directly, where the
     filters' negative lobes ring. The other reference scenes use the box filter. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="3"/>
    <default name="filter" value="mitchell"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 3, 4.5" target="0, 0.5, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="$filter"/>
        </film>
    </sensor>

    <shape type="sphere">
        <point name="center" value="-0.6, 0.8, 0"/>
        <float name="radius" value="0.8"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.4, 0.2"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.85"/><rgb name="color1" value="0.05"/>
                <transform name="to_uv"><scale value="6"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.5" y="0.3"/><rotate y="1" angle="-30"/><translate x="1.2" y="1.4" z="-0.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="6, 5, 4"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.4, 0.45, 0.5"/></emitter>
</scene>
