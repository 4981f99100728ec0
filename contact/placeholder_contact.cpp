// placeholder so the library has a source until its first file lands
namespace trackbed { int contact_placeholder = 0; }
