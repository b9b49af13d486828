// Shaders of the sample maps in maps/*.map. Every image they use is drawn by
// tools/mapkit/make_sample_textures.

// Open sky with a sun: 60 degrees up, from the south-west (yaw 45), no sky
// dome light, so shadowed floor gets nothing but what the light stage adds.
textures/samples/sky
{
	qer_editorimage textures/samples/sky.tga
	surfaceparm sky
	surfaceparm noimpact
	surfaceparm nolightmap
	surfaceparm nomarks
	q3map_sun 1 1 1 200 45 60
	{
		map textures/samples/sky.tga
	}
}

// A ceiling light panel: area light of 1000 per unit area, coloured by its image.
textures/samples/panel
{
	qer_editorimage textures/samples/panel.tga
	q3map_surfacelight 1000
	q3map_lightImage textures/samples/panel.tga
	{
		map $lightmap
	}
	{
		map textures/samples/panel.tga
		blendFunc GL_DST_COLOR GL_ZERO
	}
}

// A grate that lets half the light through: alpha 128 on every texel.
textures/samples/grate
{
	qer_editorimage textures/samples/grate.tga
	qer_trans 0.5
	surfaceparm alphashadow
	surfaceparm trans
	surfaceparm nonsolid
	surfaceparm nomarks
	cull none
	{
		map textures/samples/grate.tga
		blendFunc GL_SRC_ALPHA GL_ONE_MINUS_SRC_ALPHA
	}
}

// Plaster with a tangent-space normal map (for radiosity normal mapping).
textures/samples/bumpy
{
	qer_editorimage textures/samples/bumpy.tga
	q3map_normalImage textures/samples/bumpy_n.tga
	{
		map $lightmap
	}
	{
		map textures/samples/bumpy.tga
		blendFunc GL_DST_COLOR GL_ZERO
	}
}
