// placeholder so the library has a source until its first file lands
namespace trackbed { int track_placeholder = 0; }
