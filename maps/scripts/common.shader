// Tool textures the sample maps use.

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
