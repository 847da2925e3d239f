// Scene renderer sources live in this folder.
namespace ssao::scene {}
