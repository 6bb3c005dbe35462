<?xml version="1.0" encoding="utf-8"?>
<!-- The `volume` texture: a diffuse sphere whose reflectance is a colour grid
     (scenes/volumes/colors.vol, 8^3 RGB, trilinear) placed over the sphere's box, and a floor whose
     reflectance is a constvolume colour, under a rectangular area light. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="5"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 2.5, 4.5" target="0, 0.9, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="sphere">
        <point name="center" value="0, 1, 0"/><float name="radius" value="1"/>
        <bsdf type="diffuse">
            <texture type="volume" name="reflectance">
                <volume type="gridvolume" name="volume">
                    <string name="filename" value="../volumes/colors.vol"/>
                    <transform name="to_world"><scale value="2"/><translate x="-1" y="0" z="-1"/></transform>
                </volume>
            </texture>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse">
            <texture type="volume" name="reflectance">
                <volume type="constvolume" name="volume"><rgb name="value" value="0.6, 0.45, 0.3"/></volume>
            </texture>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="1.5" y="1"/><rotate x="1" angle="60"/><translate y="4" z="2"/></transform>
        <emitter type="area"><rgb name="radiance" value="6"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.1"/></emitter>
</scene>
