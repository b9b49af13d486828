// Tool textures the sample maps use.

// Faces nobody sees: not drawn, not lit, still solid.
textures/common/caulk
{
	surfaceparm nodraw
	surfaceparm nolightmap
	surfaceparm nomarks
}

// Sides of thin decorative brushes: not drawn, not solid, no shadow.
textures/common/nodrawnonsolid
{
	surfaceparm nodraw
	surfaceparm nonsolid
	surfaceparm trans
	surfaceparm nolightmap
	surfaceparm nomarks
}

// The point a brush entity moves and turns about (origin brushes).
textures/common/origin
{
	surfaceparm nodraw
	surfaceparm nolightmap
	surfaceparm nonsolid
	surfaceparm trans
	surfaceparm origin
}
